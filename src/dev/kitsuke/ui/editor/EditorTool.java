package dev.kitsuke.ui.editor;

import java.awt.Graphics2D;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;

/**
 * One gesture of the 2D pattern editor (draw a piece, move a point, sew, draw a stroke...). The
 * canvas hands the active tool the mouse events it does not use for navigation (middle drag and
 * Space+drag pan, the wheel zooms), with the cursor already in pattern coordinates (metres, y up).
 * Every method does nothing unless the tool overrides it.
 */
public interface EditorTool {
    /**
     * @param e the event (buttons, modifiers, screen position)
     * @param p the cursor in pattern coordinates, metres; the canvas reuses it after the call
     */
    default void pressed(MouseEvent e, Point2D p) {
    }

    /**
     * @param e the event
     * @param p the cursor in pattern coordinates, metres
     */
    default void dragged(MouseEvent e, Point2D p) {
    }

    /**
     * @param e the event
     * @param p the cursor in pattern coordinates, metres
     */
    default void released(MouseEvent e, Point2D p) {
    }

    /**
     * @param e the event
     * @param p the cursor in pattern coordinates, metres
     */
    default void moved(MouseEvent e, Point2D p) {
    }

    /**
     * Draws the tool's feedback (rubber bands, handles) over the pattern, in screen pixels.
     *
     * @param g    the graphics, in screen pixels
     * @param view the view, to place pattern points
     */
    default void paint(Graphics2D g, ViewTransform view) {
    }

    /**
     * Called when the tool becomes the active one.
     *
     * @param canvas the canvas it works on
     */
    default void activated(PatternCanvas canvas) {
    }

    /** Called when another tool takes over. */
    default void deactivated() {
    }
}
