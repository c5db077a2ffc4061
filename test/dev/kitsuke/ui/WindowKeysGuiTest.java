package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.ui.editor.StrokeTool;
import java.awt.Component;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.prefs.Preferences;
import javax.swing.Action;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JComponent;
import javax.swing.JMenu;
import javax.swing.JMenuItem;
import javax.swing.JSpinner;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/**
 * The window's keys and menus (needs a display): the menus show the keys the panes bind, a key acts once
 * and only in its pane, letters typed into the edge field stay there; File &gt; New starts the garment's
 * controls over; the editor's hints follow what happens elsewhere.
 */
@Tag("gui")
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class WindowKeysGuiTest {
    private static MainFrame frame;
    private static Preferences prefs;

    @TempDir
    static Path dir;

    @BeforeAll
    static void open() throws Exception {
        frame = GuiFrames.openDefaultScene();
        prefs = Preferences.userRoot().node("kitsuke-test-keys-" + ProcessHandle.current().pid());
        SwingUtilities.invokeAndWait(() -> frame.projects().useSurroundings(new ScriptedDialogs(ProjectDialogs.Answer.DISCARD, true), prefs, dir.resolve("user")));
    }

    @AfterAll
    static void close() throws Exception {
        GuiFrames.close(frame);
        if (prefs != null) prefs.removeNode();
    }

    private static Map<String, JMenuItem> items(String menu) {
        for (int i = 0; i < frame.getJMenuBar().getMenuCount(); i++) {
            JMenu m = frame.getJMenuBar().getMenu(i);
            if (!m.getText().equals(menu)) continue;
            Map<String, JMenuItem> out = new LinkedHashMap<>();
            for (Component c : m.getMenuComponents()) if (c instanceof JMenuItem item) out.put(item.getText(), item);
            return out;
        }
        throw new AssertionError("no menu " + menu);
    }

    /** Sends a key press to a component as if it had the focus: its bindings, its ancestors', the window's. */
    private static boolean press(Component at, int code, int modifiers, char c) {
        return SwingUtilities.processKeyBindings(new KeyEvent(at, KeyEvent.KEY_PRESSED, 0, modifiers, code, c));
    }

    @Test
    @Order(1)
    void theMenusShowThePanesKeysAndAKeyActsOnceInItsPane() throws Exception {
        int ctrl = InputEvent.CTRL_DOWN_MASK, shift = InputEvent.SHIFT_DOWN_MASK;
        Map<String, KeyStroke> garment = Map.of("Draw strokes", KeyStroke.getKeyStroke(KeyEvent.VK_K, 0), "Laser", KeyStroke.getKeyStroke(KeyEvent.VK_L, 0),
                "Drag cloth", KeyStroke.getKeyStroke(KeyEvent.VK_D, 0), "Pin", KeyStroke.getKeyStroke(KeyEvent.VK_P, 0),
                "Renumber", KeyStroke.getKeyStroke(KeyEvent.VK_R, ctrl), "Clear strokes", KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, shift),
                "Delete stroke", KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0), "Naive pins", KeyStroke.getKeyStroke(KeyEvent.VK_P, shift),
                "Drag along the body", KeyStroke.getKeyStroke(KeyEvent.VK_1, 0));
        Map<String, KeyStroke> edit = Map.of("Duplicate", KeyStroke.getKeyStroke(KeyEvent.VK_D, ctrl), "Mirror left-right", KeyStroke.getKeyStroke(KeyEvent.VK_H, 0),
                "Flip", KeyStroke.getKeyStroke(KeyEvent.VK_F, 0), "Rename\u2026", KeyStroke.getKeyStroke(KeyEvent.VK_F2, 0),
                "Delete", KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0), "Select all", KeyStroke.getKeyStroke(KeyEvent.VK_A, ctrl),
                "Renumber strokes", KeyStroke.getKeyStroke(KeyEvent.VK_R, ctrl));
        SwingUtilities.invokeAndWait(() -> {
            Map<String, JMenuItem> g = items("Garment"), e = items("Edit");
            garment.forEach((name, key) -> {
                assertThat(g.get(name).getAccelerator()).as(name).isEqualTo(key);
                Object bound = frame.dressing().getInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT).get(key);
                assertThat(bound).as("%s bound in the left pane", name).isNotNull();
                // Delete is shared with bone editing, which wraps it
                if (key.getKeyCode() != KeyEvent.VK_DELETE || key.getModifiers() != 0) {
                    assertThat(frame.dressing().getActionMap().get(bound)).as(name).isSameAs(g.get(name).getAction());
                }
            });
            edit.forEach((name, key) -> {
                assertThat(e.get(name).getAccelerator()).as(name).isEqualTo(key);
                assertThat(frame.editor().getInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT).get(key)).as("%s bound in the editor", name).isNotNull();
            });
            assertThat(g.get("Relax")).isInstanceOf(JCheckBoxMenuItem.class);
            assertThat(g.get("Strain map")).isInstanceOf(JCheckBoxMenuItem.class);
            // an on/off item shows a box while off too
            javax.swing.Icon box = javax.swing.UIManager.getIcon("CheckBoxMenuItem.checkIcon");
            assertThat(box).isInstanceOf(MenuCheckIcon.class);
            java.awt.image.BufferedImage img = new java.awt.image.BufferedImage(box.getIconWidth(), box.getIconHeight(), java.awt.image.BufferedImage.TYPE_INT_ARGB);
            java.awt.Graphics2D g2 = img.createGraphics();
            box.paintIcon(new JCheckBoxMenuItem("off", false), g2, 0, 0);
            g2.dispose();
            int painted = 0;
            for (int y = 0; y < img.getHeight(); y++) for (int x = 0; x < img.getWidth(); x++) if ((img.getRGB(x, y) >>> 24) != 0) painted++;
            assertThat(painted).as("pixels of the empty box").isGreaterThan(10);

            // K in the 3D view turns Draw on once (twice would leave it off), K again off
            Action draw = g.get("Draw strokes").getAction();
            assertThat(press(frame.view3d(), KeyEvent.VK_K, 0, 'k')).isTrue();
            assertThat(draw.getValue(Action.SELECTED_KEY)).isEqualTo(true);
            press(frame.view3d(), KeyEvent.VK_K, 0, 'k');
            assertThat(draw.getValue(Action.SELECTED_KEY)).isEqualTo(false);
            // D in the editor is not the 3D view's Drag: the menu only shows the key
            Action drag = g.get("Drag cloth").getAction();
            Object dragBefore = drag.getValue(Action.SELECTED_KEY);
            assertThat(press(frame.editor().canvas(), KeyEvent.VK_D, 0, 'd')).isFalse();
            assertThat(drag.getValue(Action.SELECTED_KEY)).isEqualTo(dragBefore);

            // a letter typed into the edge field is typing; on the canvas it picks a tool
            JSpinner edge = findSpinner(frame.editor());
            Component text = ((JSpinner.DefaultEditor) edge.getEditor()).getTextField();
            assertThat(press(text, KeyEvent.VK_R, 0, 'r')).isFalse();
            assertThat(press(text, KeyEvent.VK_A, 0, 'a')).isFalse();
            assertThat(frame.editor().activeTool().label()).isEqualTo("Select");
            press(frame.editor().canvas(), KeyEvent.VK_R, 0, 'r');
            assertThat(frame.editor().activeTool().label()).isEqualTo("Rotate");
            frame.editor().selectTool("Select");
        });
    }

    private static JSpinner findSpinner(java.awt.Container c) {
        for (Component k : c.getComponents()) {
            if (k instanceof JSpinner s) return s;
            if (k instanceof java.awt.Container inner && findSpinner(inner) != null) return findSpinner(inner);
        }
        return null;
    }

    @Test
    @Order(2)
    void anEditElsewhereEndsTheEditorsHintAndNewStartsTheGarmentsControlsOver() throws Exception {
        ToggleAction refine = Edt.call(() -> frame.dressing().projectToggles().get("refine"));
        SwingUtilities.invokeAndWait(() -> {
            frame.editor().selectTool("Stroke");
            ((StrokeTool) frame.editor().activeTool()).finish(0, new float[] {0f, 0.4f, 0f, 0.25f});
            assertThat(frame.editor().statusMessage()).endsWith("if it is not there yet)");
            // an edit in the other pane: the hint no longer holds
            refine.setOn(true);
            assertThat(frame.editor().statusMessage()).isEqualTo(frame.editor().activeTool().hint());
            // back to the default pattern's strokes, Refine off
            frame.history().undoStep();
            frame.history().undoStep();
            assertThat(refine.isOn()).isFalse();
            frame.editor().selectTool("Select");
            frame.editor().canvas().dispatchEvent(new MouseEvent(frame.editor().canvas(), MouseEvent.MOUSE_MOVED, 0, 0, 100, 100, 0, false));
            assertThat(frame.editor().cursorText()).contains("px/cm");
        });
        // a garment: Drag is the tool
        Edt.call(() -> {
            frame.editor().meshOverlay().setEdgeLength(0.03, frame.editor().document().pattern());
            return frame.dressing().wrap();
        });
        GuiFrames.awaitGarment(frame);
        assertThat(Edt.call(() -> GuiFrames.button(frame.dressing(), "Drag").isSelected())).isTrue();
        SwingUtilities.invokeAndWait(() -> refine.setOn(true));
        // drawing strokes on both sides when New is chosen
        SwingUtilities.invokeAndWait(() -> {
            GuiFrames.button(frame.dressing(), "Draw").doClick();
            frame.editor().selectTool("Stroke");
            assertThat(frame.editor().activeTool()).isInstanceOf(dev.kitsuke.ui.editor.StrokeTool.class);
        });

        SwingUtilities.invokeAndWait(() -> frame.projects().newProject.actionPerformed(new ActionEvent(frame, ActionEvent.ACTION_PERFORMED, "New")));
        for (int i = 0; i < 300 && !Edt.call(() -> frame.status().message()).startsWith("New project"); i++) Thread.sleep(50);
        SwingUtilities.invokeAndWait(() -> {
            assertThat(frame.status().message()).startsWith("New project");
            assertThat(frame.dressing().garment()).isNull();
            assertThat(refine.isOn()).as("Refine").isFalse();
            assertThat(GuiFrames.button(frame.dressing(), "Drag").isSelected()).as("Drag").isFalse();
            assertThat(GuiFrames.button(frame.dressing(), "Pin").isSelected()).as("Pin").isFalse();
            assertThat(GuiFrames.button(frame.dressing(), "Draw").isSelected()).as("Draw").isFalse();
            assertThat(frame.editor().activeTool()).isInstanceOf(dev.kitsuke.ui.editor.SelectTool.class);
            assertThat(frame.editor().statusMessage()).doesNotContain("Snapping");
            assertThat(frame.editor().cursorText()).isBlank();
        });
    }

    @Test
    @Order(3)
    void inANarrowWindowEveryToolBarControlIsInReach() throws Exception {
        SwingUtilities.invokeAndWait(() -> frame.setSize(800, 560));
        // the rows settle after the new width is known
        for (int i = 0; i < 5; i++) {
            Thread.sleep(100);
            SwingUtilities.invokeAndWait(frame::validate);
        }
        SwingUtilities.invokeAndWait(() -> {
            java.util.List<javax.swing.JToolBar> bars = new java.util.ArrayList<>();
            collect(frame.dressing(), javax.swing.JToolBar.class, bars);
            collect(frame.editor(), javax.swing.JToolBar.class, bars);
            assertThat(bars).hasSizeGreaterThanOrEqualTo(3);
            java.awt.Rectangle window = frame.getContentPane().getBounds();
            for (javax.swing.JToolBar bar : bars) {
                for (Component c : bar.getComponents()) {
                    if (!(c instanceof javax.swing.AbstractButton || c instanceof JSpinner)) continue;
                    java.awt.Rectangle r = SwingUtilities.convertRectangle(bar, c.getBounds(), frame.getContentPane());
                    assertThat(bar.getBounds().contains(new java.awt.Rectangle(c.getBounds().x + bar.getX(), c.getBounds().y + bar.getY(), c.getWidth(), c.getHeight())))
                            .as("%s within its tool bar", describe(c)).isTrue();
                    assertThat(window.contains(r)).as("%s within the window", describe(c)).isTrue();
                }
            }
            assertThat(GuiFrames.button(frame.dressing(), "Bones")).as("Bones at 800 x 560").isNotNull();
        });
    }

    private static String describe(Component c) {
        return c instanceof javax.swing.AbstractButton b && b.getText() != null && !b.getText().isEmpty() ? b.getText() : c.getClass().getSimpleName();
    }

    private static <T> void collect(java.awt.Container c, Class<T> type, java.util.List<T> into) {
        for (Component k : c.getComponents()) {
            if (type.isInstance(k)) into.add(type.cast(k));
            else if (k instanceof java.awt.Container inner) collect(inner, type, into);
        }
    }
}
