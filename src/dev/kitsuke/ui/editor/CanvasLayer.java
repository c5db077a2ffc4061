package dev.kitsuke.ui.editor;

import java.awt.Graphics2D;

/**
 * Something the pattern canvas draws between its grid and the active tool's feedback: the pattern's
 * pieces, seams, strokes. Layers paint in the order they were added.
 */
@FunctionalInterface
public interface CanvasLayer {
    /**
     * @param g    the graphics, in screen pixels, antialiased
     * @param view the view, to place pattern points
     */
    void paint(Graphics2D g, ViewTransform view);
}
