package dev.kitsuke.ui;

import java.util.List;
import javax.swing.Action;

/**
 * The 3D view's stroke tool as one choice: off, <b>Draw</b> (a drag draws one stroke) or <b>Laser</b> (a drag
 * draws on the front and the back at once, two strokes). Their buttons, menu items and keys (K, L) share two
 * toggles of which at most one is on: choosing one releases the other, choosing the one that is on turns the
 * stroke tool off. Event thread.
 */
final class StrokeTools {
    /** Told the choice after every change. */
    @FunctionalInterface
    interface Listener {
        /**
         * @param drawing whether drags draw strokes
         * @param laser   whether they draw on the front and the back at once
         */
        void changed(boolean drawing, boolean laser);
    }

    /** Draw: one stroke a drag. */
    final ToggleAction draw;
    /** Laser: two strokes a drag, front and back. */
    final ToggleAction laser;

    /** @param listener told the choice after every change */
    StrokeTools(Listener listener) {
        ToggleAction[] self = new ToggleAction[2];
        draw = self[0] = new ToggleAction("Draw strokes", "<html><b>Draw strokes (K)</b><br>Drag on the body to draw a stroke; strokes are numbered 1, 2, 3... in drawing order."
                + "<br>A drag that starts on the garment draws on the cloth (green); Ctrl+drag draws on the body through it.<br>Right drag turns the view.</html>",
                null, on -> choose(self[1], on, listener));
        laser = self[1] = new ToggleAction("Laser", "<html><b>Laser mode (L)</b><br>One drag draws on the front and the back of the body at once: two numbered strokes."
                + "<br>Draw (K) goes back to one stroke a drag.</html>",
                null, on -> choose(self[0], on, listener));
    }

    private void choose(ToggleAction other, boolean on, Listener listener) {
        // one choice: the other button comes up (without being told: the tool stays on, in the new mode)
        if (on) other.putValue(Action.SELECTED_KEY, false);
        listener.changed(isOn(), laser.isOn());
    }

    /** @return whether the stroke tool is on (Draw or Laser) */
    boolean isOn() {
        return draw.isOn() || laser.isOn();
    }

    /** @return whether Laser is the choice */
    boolean laserOn() {
        return laser.isOn();
    }

    /** Turns the stroke tool off, as clicking the pressed button would (nothing when it is off). */
    void off() {
        if (draw.isOn()) draw.setOn(false);
        if (laser.isOn()) laser.setOn(false);
    }

    /** @return Draw and Laser */
    List<ToggleAction> toggles() {
        return List.of(draw, laser);
    }
}
