package dev.kitsuke.ui.editor;

import java.awt.geom.AffineTransform;
import java.awt.geom.NoninvertibleTransformException;
import java.awt.geom.Point2D;

/**
 * The 2D editor's view: pattern coordinates (metres, x right, y up) to screen pixels (y down), a
 * uniform scale and a translation. Zooming keeps the point under the cursor in place.
 */
public final class ViewTransform {
    /** Closest zoom: 20,000 pixels per metre (0.05 mm per pixel). */
    public static final double MAX_SCALE = 20000;
    /** Farthest zoom: 20 pixels per metre. */
    public static final double MIN_SCALE = 20;

    private double scale = 400;
    private double originX;
    private double originY;
    private final AffineTransform toScreen = new AffineTransform();
    private final AffineTransform toPattern = new AffineTransform();

    /** A view at 400 px/m with the pattern origin at the screen origin. */
    public ViewTransform() {
        update();
    }

    /** @return pixels per metre */
    public double scale() {
        return scale;
    }

    /** @return pattern to screen; do not change it */
    public AffineTransform toScreen() {
        return toScreen;
    }

    /**
     * @param x    pattern x, metres
     * @param y    pattern y, metres
     * @param dest receives screen pixels
     * @return dest
     */
    public Point2D toScreen(double x, double y, Point2D dest) {
        dest.setLocation(originX + x * scale, originY - y * scale);
        return dest;
    }

    /**
     * @param sx   screen x, pixels
     * @param sy   screen y, pixels
     * @param dest receives pattern coordinates, metres
     * @return dest
     */
    public Point2D toPattern(double sx, double sy, Point2D dest) {
        dest.setLocation((sx - originX) / scale, (originY - sy) / scale);
        return dest;
    }

    /**
     * Moves the view with the cursor.
     *
     * @param dx pixels
     * @param dy pixels (down positive)
     */
    public void pan(double dx, double dy) {
        originX += dx;
        originY += dy;
        update();
    }

    /**
     * Zooms by a factor, keeping the pattern point under (sx, sy) fixed; the scale is clamped to
     * [{@link #MIN_SCALE}, {@link #MAX_SCALE}].
     *
     * @param factor above 1 zooms in
     * @param sx     screen x of the fixed point
     * @param sy     screen y of the fixed point
     */
    public void zoomAbout(double factor, double sx, double sy) {
        double s = Math.max(MIN_SCALE, Math.min(MAX_SCALE, scale * factor));
        double px = (sx - originX) / scale, py = (originY - sy) / scale;
        scale = s;
        originX = sx - px * s;
        originY = sy + py * s;
        update();
    }

    /**
     * Shows a pattern rectangle whole, centred in a screen area, with a margin.
     *
     * @param minX   pattern rectangle, metres
     * @param minY   pattern rectangle
     * @param maxX   pattern rectangle
     * @param maxY   pattern rectangle
     * @param width  screen area, pixels
     * @param height screen area, pixels
     */
    public void fit(double minX, double minY, double maxX, double maxY, int width, int height) {
        double w = Math.max(1e-3, maxX - minX), h = Math.max(1e-3, maxY - minY);
        scale = Math.max(MIN_SCALE, Math.min(MAX_SCALE, 0.9 * Math.min(width / w, height / h)));
        originX = width / 2.0 - (minX + maxX) / 2 * scale;
        originY = height / 2.0 + (minY + maxY) / 2 * scale;
        update();
    }

    private void update() {
        toScreen.setTransform(scale, 0, 0, -scale, originX, originY);
        try {
            toPattern.setTransform(toScreen.createInverse());
        } catch (NoninvertibleTransformException e) {
            throw new IllegalStateException("scale is never zero", e);
        }
    }

    /** @return screen to pattern; do not change it */
    public AffineTransform toPattern() {
        return toPattern;
    }
}
