package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.BorderLayout;
import java.awt.Component;
import java.awt.Rectangle;
import javax.swing.JLabel;
import javax.swing.JPanel;
import org.junit.jupiter.api.Test;

/** The status bar keeps its message readable at any window width: one row when all fits, else the message on a row of its own. */
class StatusBarTest {
    private static final String WARNING = "Wrapped in 3.3 s \u2014 quality bars not met: 130 edges through the body, 530 flipped, strain max 901 %";
    private static final String FIGURES = "inside 12, crossing 130, flipped 530, NaN 0, strain max 901.0% mean 4.20%, wrap 3.30 s";

    /** The bar at the bottom of a window of the given width, laid out. */
    private static StatusBar laidOut(int width) {
        StatusBar bar = new StatusBar();
        bar.warning(WARNING);
        bar.garment(FIGURES, false);
        bar.info("default character, 1.63 m tall");
        JPanel window = new JPanel(new BorderLayout());
        window.add(bar, BorderLayout.SOUTH);
        window.setSize(width, 800);
        window.doLayout();
        bar.doLayout();
        return bar;
    }

    private static JLabel label(StatusBar bar, String text) {
        for (Component c : bar.getComponents()) if (c instanceof JLabel l && text.equals(l.getText())) return l;
        throw new AssertionError("no label " + text);
    }

    @Test
    void aWideWindowShowsEverythingInOneRowAtFullLength() {
        StatusBar bar = laidOut(2400);
        JLabel message = label(bar, WARNING), figures = label(bar, FIGURES);
        assertThat(message.getWidth()).isGreaterThanOrEqualTo(message.getPreferredSize().width);
        assertThat(figures.getWidth()).isEqualTo(figures.getPreferredSize().width);
        assertThat(figures.getY()).isEqualTo(message.getY());
        assertThat(figures.getX()).isGreaterThan(message.getX() + message.getWidth());
    }

    @Test
    void aNarrowWindowGivesTheMessageARowOfItsOwnAndKeepsEveryPartInside() {
        StatusBar wide = laidOut(2400);
        for (int width : new int[] {900, 500, 160}) {
            StatusBar bar = laidOut(width);
            JLabel message = label(bar, WARNING), figures = label(bar, FIGURES);
            assertThat(bar.getHeight()).as("width %d", width).isGreaterThan(wide.getHeight());
            // the message above the rest, the whole width of the bar (elided only past that, whole in its tooltip)
            assertThat(message.getY() + message.getHeight()).isLessThanOrEqualTo(figures.getY());
            assertThat(message.getWidth()).isEqualTo(width - 16);
            assertThat(message.getToolTipText()).isEqualTo(WARNING);
            assertThat(figures.getToolTipText()).contains(FIGURES);
            // the figures give way before the scene facts, and only where the row is too short for both
            if (width >= 500) assertThat(figures.getWidth()).as("width %d", width).isGreaterThan(0);
            Rectangle inside = new Rectangle(0, 0, bar.getWidth(), bar.getHeight());
            for (Component c : bar.getComponents()) {
                if (c.isVisible() && c.getWidth() > 0) assertThat(inside.contains(c.getBounds())).as("%s at width %d", c, width).isTrue();
            }
        }
    }

    @Test
    void theHeightFollowsTheWidthAloneNotTheMessageNorTheProgress() {
        for (int width : new int[] {2400, 1280, 900}) {
            StatusBar bar = laidOut(width);
            int height = bar.getPreferredSize().height;
            bar.show("Saved");
            bar.garment("");
            assertThat(bar.getPreferredSize().height).as("short message, width %d", width).isEqualTo(height);
            bar.startProgress("Wrapping", () -> { });
            bar.show(WARNING + "; " + WARNING);
            assertThat(bar.getPreferredSize().height).as("long message and progress, width %d", width).isEqualTo(height);
        }
    }

    /** A body file with a very long name: its facts are cut short, and the bar keeps its height. */
    @Test
    void aLongBodyNameIsCutShortAndKeepsTheHeight() {
        for (int width : new int[] {2400, 1280}) {
            StatusBar bar = laidOut(width);
            int height = bar.getPreferredSize().height;
            String facts = "a-body-exported-with-every-option-spelled-out-in-its-name-".repeat(4) + "final.obj, 1.75 m tall";
            bar.info(facts);
            assertThat(bar.getPreferredSize().height).as("width %d", width).isEqualTo(height);
            bar.getParent().doLayout();
            bar.doLayout();
            JLabel info = label(bar, facts);
            assertThat(info.getWidth()).as("width %d", width).isLessThan(info.getPreferredSize().width).isGreaterThan(0);
            assertThat(info.getToolTipText()).isEqualTo(facts);
        }
    }

    @Test
    void aShortMessageStaysInTheRowOfTheFiguresWhereTheRowHasRoom() {
        StatusBar bar = laidOut(2400);
        bar.show("Saved");
        bar.getParent().doLayout();
        bar.doLayout();
        JLabel message = label(bar, "Saved"), figures = label(bar, FIGURES);
        assertThat(figures.getY()).isEqualTo(message.getY());
        assertThat(message.getWidth()).isGreaterThanOrEqualTo(message.getPreferredSize().width);
    }

    @Test
    void aLongMessagesTooltipWrapsAndAShortOneIsItself() {
        assertThat(StatusBar.tip("")).isNull();
        assertThat(StatusBar.tip(WARNING)).isEqualTo(WARNING);
        String longer = WARNING + "; strain up to 254 % with 6 pieces reached only through seams, without a stroke: 'a<b' & more";
        String tip = StatusBar.tip(longer);
        assertThat(tip).startsWith("<html><body width='" + StatusBar.TIP_WIDTH + "'>").endsWith("'a&lt;b' &amp; more</body></html>");
        // laid out, it is no wider than the width asked for, in several lines
        JLabel shown = new JLabel(tip);
        assertThat(shown.getPreferredSize().width).isLessThanOrEqualTo(StatusBar.TIP_WIDTH);
        assertThat(shown.getPreferredSize().height).isGreaterThan(2 * new JLabel("x").getPreferredSize().height);
    }

    @Test
    void aHintGoesWithTheNextEditAsAnAlarmDoesAndAPlainMessageStays() {
        StatusBar bar = new StatusBar();
        bar.hint("Imported shirt.svg: 2 pieces, no seams: sew them (W), then draw strokes (K) on the pattern and the body");
        bar.clearAlarm();
        assertThat(bar.message()).isBlank();
        bar.show("Saved shirt.kitsuke");
        bar.clearAlarm();
        assertThat(bar.message()).isEqualTo("Saved shirt.kitsuke");
        bar.hint("next");
        bar.show("Opened");
        bar.clearAlarm();
        assertThat(bar.message()).isEqualTo("Opened");
    }
}
