package dev.kitsuke.ui.view3d;

import dev.kitsuke.render.Camera;
import java.awt.Graphics2D;

/**
 * Draws over the 3D frame in Java2D (text the GL frame cannot: stroke numbers, hints), placing world
 * points with the camera that drew the frame shown.
 */
@FunctionalInterface
public interface ViewPainter {
    /**
     * @param g      the graphics, in panel pixels, antialiased
     * @param camera the camera of the frame on screen (project points with it; do not change it)
     */
    void paint(Graphics2D g, Camera camera);
}
