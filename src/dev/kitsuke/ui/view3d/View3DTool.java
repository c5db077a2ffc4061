package dev.kitsuke.ui.view3d;

import dev.kitsuke.render.Camera;
import java.awt.Graphics2D;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;

/**
 * One gesture in the 3D view (draw a stroke on the body, drag the cloth, place a pin). While a tool
 * is active it receives the left button; the view keeps right drag to turn, middle drag or
 * Shift + drag to pan, and the wheel to zoom (unless the tool takes it). The camera passed is up to date with the panel's
 * size, so {@link Camera#ray} gives the pick ray under the cursor. Every method does nothing unless
 * the tool overrides it.
 */
public interface View3DTool {
    /**
     * @param e      the event
     * @param camera the view's camera (do not change it)
     */
    default void pressed(MouseEvent e, Camera camera) {
    }

    /**
     * @param e      the event
     * @param camera the view's camera
     */
    default void dragged(MouseEvent e, Camera camera) {
    }

    /**
     * @param e      the event
     * @param camera the view's camera
     */
    default void released(MouseEvent e, Camera camera) {
    }

    /**
     * @param e      the event
     * @param camera the view's camera
     */
    default void moved(MouseEvent e, Camera camera) {
    }

    /**
     * @param e      the wheel event
     * @param camera the view's camera
     * @return whether the tool took it (else the view zooms)
     */
    default boolean wheel(MouseWheelEvent e, Camera camera) {
        return false;
    }

    /**
     * Draws the tool's feedback over the frame.
     *
     * @param g      the graphics, in panel pixels
     * @param camera the camera of the frame on screen
     */
    default void paint(Graphics2D g, Camera camera) {
    }
}
