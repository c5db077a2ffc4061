package dev.kitsuke.pattern;

/**
 * Sews a span of an edge of piece A to a span of an edge of piece B (the same piece or another).
 * Spans are fractions of the edge's arc length, {@code 0 <= a0 < a1 <= 1}, measured from the edge's
 * start. Unreversed, the span's start on A meets the span's start on B and its end meets B's end;
 * {@code reversed} makes A's start meet B's end. Two pieces whose outlines both run counter-clockwise
 * seen from their fronts, sewn front-out without a twist, meet reversed.
 *
 * @param pieceA   index of piece A in the pattern
 * @param edgeA    edge index on piece A
 * @param a0       start of the span on A, fraction of arc length
 * @param a1       end of the span on A
 * @param pieceB   index of piece B
 * @param edgeB    edge index on piece B
 * @param b0       start of the span on B
 * @param b1       end of the span on B
 * @param reversed true when A's start meets B's end
 */
public record Seam(int pieceA, int edgeA, double a0, double a1, int pieceB, int edgeB, double b0, double b1, boolean reversed) {
    /** Relative length difference above which the editor warns. */
    public static final double MISMATCH_WARNING = 0.01;

    /**
     * Checks the seam.
     *
     * @param pieceA   index of piece A
     * @param edgeA    edge on A
     * @param a0       span start on A
     * @param a1       span end on A
     * @param pieceB   index of piece B
     * @param edgeB    edge on B
     * @param b0       span start on B
     * @param b1       span end on B
     * @param reversed true when A's start meets B's end
     * @throws IllegalArgumentException on negative indices or spans outside {@code 0 <= start < end <= 1}
     */
    public Seam {
        if (pieceA < 0 || edgeA < 0 || pieceB < 0 || edgeB < 0) throw new IllegalArgumentException("seam indices must be >= 0");
        if (!(0 <= a0 && a0 < a1 && a1 <= 1) || !(0 <= b0 && b0 < b1 && b1 <= 1)) {
            throw new IllegalArgumentException("seam spans must satisfy 0 <= start < end <= 1");
        }
        if (pieceA == pieceB && edgeA == edgeB && a0 < b1 && b0 < a1) {
            throw new IllegalArgumentException("a seam cannot sew a span to itself");
        }
    }

    /**
     * A seam joining two whole edges.
     *
     * @param pieceA   piece A
     * @param edgeA    edge on A
     * @param pieceB   piece B
     * @param edgeB    edge on B
     * @param reversed true when A's start meets B's end
     * @return the seam
     */
    public static Seam of(int pieceA, int edgeA, int pieceB, int edgeB, boolean reversed) {
        return new Seam(pieceA, edgeA, 0, 1, pieceB, edgeB, 0, 1, reversed);
    }

    /**
     * @param p the pattern the seam belongs to
     * @return the arc length of the span on A, metres
     */
    public double lengthA(Pattern p) {
        return p.pieces().get(pieceA).outline().edge(edgeA).length() * (a1 - a0);
    }

    /**
     * @param p the pattern the seam belongs to
     * @return the arc length of the span on B, metres
     */
    public double lengthB(Pattern p) {
        return p.pieces().get(pieceB).outline().edge(edgeB).length() * (b1 - b0);
    }

    /**
     * The relative length difference {@code |lA - lB| / max(lA, lB)} (arc-length fractions of a curve are
     * exact, so the span length is the edge length times the span fraction).
     *
     * @param p the pattern the seam belongs to
     * @return the mismatch, 0 for equal lengths
     */
    public double mismatch(Pattern p) {
        double la = lengthA(p), lb = lengthB(p), m = Math.max(la, lb);
        return m > 0 ? Math.abs(la - lb) / m : 0;
    }

    /**
     * @param p the pattern the seam belongs to
     * @return true when the two sides differ by more than {@link #MISMATCH_WARNING}
     */
    public boolean lengthsDiffer(Pattern p) {
        return mismatch(p) > MISMATCH_WARNING;
    }

    /**
     * @param piece a piece index
     * @return true when either side of the seam lies on that piece
     */
    public boolean touches(int piece) {
        return pieceA == piece || pieceB == piece;
    }
}
