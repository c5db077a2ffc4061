package dev.kitsuke.pattern;

/**
 * A straight line segment in a piece's frame (metres): a cut-on-fold line or a grain line.
 *
 * @param x0 start x
 * @param y0 start y
 * @param x1 end x
 * @param y1 end y
 */
public record Segment2D(double x0, double y0, double x1, double y1) {
    /**
     * Checks the coordinates.
     *
     * @param x0 start x
     * @param y0 start y
     * @param x1 end x
     * @param y1 end y
     * @throws IllegalArgumentException on a non-finite coordinate
     */
    public Segment2D {
        if (!(Double.isFinite(x0) && Double.isFinite(y0) && Double.isFinite(x1) && Double.isFinite(y1))) {
            throw new IllegalArgumentException("segment coordinates must be finite");
        }
    }

    /** @return the length in metres */
    public double length() {
        return Math.hypot(x1 - x0, y1 - y0);
    }
}
