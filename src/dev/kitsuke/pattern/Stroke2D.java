package dev.kitsuke.pattern;

import java.util.Arrays;

/**
 * A correspondence stroke drawn on a piece: a polyline in the piece's frame (metres) with its order
 * number; pattern stroke k pairs with body stroke k. Immutable.
 */
public final class Stroke2D {
    private final int piece;
    private final float[] points;
    private final int order;

    /**
     * @param piece  index of the piece it lies on
     * @param points #P*2 packed xy in the piece's frame, P >= 2, finite (copied)
     * @param order  the order number, >= 1
     * @throws IllegalArgumentException on bad shapes or values
     */
    public Stroke2D(int piece, float[] points, int order) {
        if (piece < 0) throw new IllegalArgumentException("piece index must be >= 0");
        if (points.length < 4 || points.length % 2 != 0) throw new IllegalArgumentException("a stroke needs at least 2 points as x, y pairs");
        for (float v : points) if (!Float.isFinite(v)) throw new IllegalArgumentException("stroke coordinates must be finite");
        if (order < 1) throw new IllegalArgumentException("stroke order numbers start at 1");
        this.piece = piece;
        this.points = points.clone();
        this.order = order;
    }

    /** @return index of the piece the stroke lies on */
    public int piece() { return piece; }

    /** @return a copy of the points, #P*2 packed xy in the piece's frame */
    public float[] points() { return points.clone(); }

    /** @return P, the number of points */
    public int pointCount() { return points.length / 2; }

    /**
     * @param i point index
     * @return x of point i
     */
    public float x(int i) { return points[2 * i]; }

    /**
     * @param i point index
     * @return y of point i
     */
    public float y(int i) { return points[2 * i + 1]; }

    /** @return the order number (1, 2, 3, ... in drawing order) */
    public int order() { return order; }

    /** @return the polyline's length in metres */
    public double length() {
        double l = 0;
        for (int i = 2; i < points.length; i += 2) l += Math.hypot(points[i] - points[i - 2], points[i + 1] - points[i - 1]);
        return l;
    }

    /**
     * @param n the new order number
     * @return this stroke renumbered
     */
    public Stroke2D withOrder(int n) { return new Stroke2D(piece, points, n); }

    /**
     * @param p the new piece index
     * @return this stroke on another piece index (same points)
     */
    public Stroke2D withPiece(int p) { return new Stroke2D(p, points, order); }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof Stroke2D)) return false;
        Stroke2D s = (Stroke2D) o;
        return piece == s.piece && order == s.order && Arrays.equals(points, s.points);
    }

    @Override
    public int hashCode() {
        return (piece * 31 + order) * 31 + Arrays.hashCode(points);
    }
}
