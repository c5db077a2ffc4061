package dev.kitsuke.ui;

import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import javax.swing.Action;
import javax.swing.KeyStroke;

/** The two strain maps' toggles (Ctrl+T edge strain, Ctrl+Shift+T area strain), which exclude each other. */
final class StrainToggles {
    /** Colours by each triangle's largest edge strain. */
    final ToggleAction edge;
    /** Colours by each triangle's area strain. */
    final ToggleAction area;
    private final GarmentView shown;

    /** @param shown the garment view the maps colour */
    StrainToggles(GarmentView shown) {
        this.shown = shown;
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        edge = new ToggleAction("Strain map", "<html><b>Strain map (Ctrl+T)</b><br>Colour each cloth triangle by its largest edge strain |l / l\u2080 \u2212 1|;"
                + "<br>the legend is at the lower left.</html>", KeyStroke.getKeyStroke(KeyEvent.VK_T, ctrl), on -> set(on, false));
        area = new ToggleAction("Area strain map", "<html><b>Area strain map (Ctrl+Shift+T)</b><br>Colour each cloth triangle by its area strain |A / A\u2080 \u2212 1|.</html>",
                KeyStroke.getKeyStroke(KeyEvent.VK_T, ctrl | InputEvent.SHIFT_DOWN_MASK), on -> set(on, true));
    }

    private void set(boolean on, boolean isArea) {
        if (on) (isArea ? edge : area).putValue(Action.SELECTED_KEY, false);
        shown.setStrain(edge.isOn() ? GarmentView.Strain.EDGE : area.isOn() ? GarmentView.Strain.AREA : GarmentView.Strain.NONE);
    }
}
