package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.event.ActionEvent;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JToggleButton;
import org.junit.jupiter.api.Test;

/** Draw and Laser are one choice: their buttons, menu items and keys never show both pressed. */
class StrokeToolsTest {
    private final List<String> told = new ArrayList<>();
    private final StrokeTools tools = new StrokeTools((drawing, laser) -> told.add(drawing ? laser ? "laser" : "draw" : "off"));
    private final JToggleButton draw = new JToggleButton(tools.draw), laser = new JToggleButton(tools.laser);
    private final JCheckBoxMenuItem drawItem = new JCheckBoxMenuItem(tools.draw), laserItem = new JCheckBoxMenuItem(tools.laser);

    /** A key bound to the action (K, L): its source is the pane, not a button. */
    private void key(ToggleAction a) {
        a.actionPerformed(new ActionEvent(this, ActionEvent.ACTION_PERFORMED, "key"));
    }

    private void assertPressed(boolean d, boolean l) {
        assertThat(draw.isSelected()).as("Draw button").isEqualTo(d);
        assertThat(laser.isSelected()).as("Laser button").isEqualTo(l);
        assertThat(drawItem.isSelected()).as("Draw menu item").isEqualTo(d);
        assertThat(laserItem.isSelected()).as("Laser menu item").isEqualTo(l);
    }

    @Test
    void choosingOneReleasesTheOtherAndTheToolKeepsDrawingInTheNewMode() {
        draw.doClick();
        assertPressed(true, false);
        laser.doClick();
        assertPressed(false, true);
        assertThat(tools.isOn()).isTrue();
        assertThat(tools.laserOn()).isTrue();
        draw.doClick();
        assertPressed(true, false);
        assertThat(told).containsExactly("draw", "laser", "draw");
    }

    @Test
    void theKeysMakeTheSameChoiceAndPressingTheChosenOneTurnsTheToolOff() {
        key(tools.laser);
        assertPressed(false, true);
        key(tools.draw);
        assertPressed(true, false);
        key(tools.draw);
        assertPressed(false, false);
        laser.doClick();
        key(tools.laser);
        assertPressed(false, false);
        assertThat(tools.isOn()).isFalse();
        assertThat(told).containsExactly("laser", "draw", "off", "laser", "off");
    }

    @Test
    void offReleasesWhicheverIsPressedAndTellsOnce() {
        laserItem.doClick();
        assertPressed(false, true);
        tools.off();
        assertPressed(false, false);
        tools.off();
        assertThat(told).containsExactly("laser", "off");
    }
}
