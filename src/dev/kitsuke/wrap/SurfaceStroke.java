package dev.kitsuke.wrap;

import java.util.Arrays;

/**
 * A numbered stroke drawn in the 3D view, on the body or on a dressed garment (PAPER.md Technique 1,
 * Fig. 2 and 3). Immutable.
 * <ul>
 * <li>{@code points}: #P*3 world points where it was drawn (on the body surface, or on the cloth as it
 *     was then), metres</li>
 * <li>{@code clothTri}: #P the cloth triangle under each point (cloth strokes only, else null)</li>
 * <li>{@code clothBary}: #P*2 barycentrics (b1, b2) of each point in its triangle: the point is
 *     (1 - b1 - b2) A + b1 B + b2 C for the triangle's corners A, B, C (cloth strokes only, else null)</li>
 * </ul>
 * A cloth stroke is tied to the garment's triangles, so it follows the cloth as it moves.
 */
public final class SurfaceStroke {
    /** What a stroke was drawn on. */
    public enum Surface {
        /** The character's body: it pairs with a stroke on the pattern or on the cloth. */
        BODY,
        /** A dressed garment: it stands for a pattern stroke when wrapping again (Fig. 3). */
        CLOTH
    }

    private final Surface surface;
    private final float[] points;
    private final int[] clothTri;
    private final float[] clothBary;
    private final int order;

    private SurfaceStroke(Surface surface, float[] points, int[] clothTri, float[] clothBary, int order) {
        if (points.length < 6 || points.length % 3 != 0) throw new IllegalArgumentException("a stroke needs at least 2 xyz points");
        for (float v : points) if (!Float.isFinite(v)) throw new IllegalArgumentException("stroke coordinates must be finite");
        if (order < 1) throw new IllegalArgumentException("stroke numbers start at 1");
        if (clothTri != null && (clothTri.length * 3 != points.length || clothBary.length != clothTri.length * 2)) {
            throw new IllegalArgumentException("a cloth stroke needs one triangle and two barycentrics per point");
        }
        this.surface = surface;
        this.points = points.clone();
        this.clothTri = clothTri == null ? null : clothTri.clone();
        this.clothBary = clothBary == null ? null : clothBary.clone();
        this.order = order;
    }

    /**
     * @param points #P*3 points on the body surface (copied), P &gt;= 2
     * @param order  its number, &gt;= 1
     * @return a body stroke
     */
    public static SurfaceStroke onBody(float[] points, int order) {
        return new SurfaceStroke(Surface.BODY, points, null, null, order);
    }

    /**
     * @param points    #P*3 points on the cloth (copied), P &gt;= 2
     * @param clothTri  #P cloth triangle under each point (copied)
     * @param clothBary #P*2 barycentrics (b1, b2) of each point (copied)
     * @param order     its number, &gt;= 1
     * @return a cloth stroke
     */
    public static SurfaceStroke onCloth(float[] points, int[] clothTri, float[] clothBary, int order) {
        return new SurfaceStroke(Surface.CLOTH, points, clothTri, clothBary, order);
    }

    /** @return what it was drawn on */
    public Surface surface() {
        return surface;
    }

    /** @return its number on its own surface (1, 2, 3, ... in drawing order unless renumbered) */
    public int order() {
        return order;
    }

    /** @return P, the number of points */
    public int pointCount() {
        return points.length / 3;
    }

    /** @return a copy of the points where it was drawn, #P*3 */
    public float[] points() {
        return points.clone();
    }

    /** @return a copy of the cloth triangles under the points (#P), or null for a body stroke */
    public int[] clothTri() {
        return clothTri == null ? null : clothTri.clone();
    }

    /** @return a copy of the barycentrics of the points (#P*2), or null for a body stroke */
    public float[] clothBary() {
        return clothBary == null ? null : clothBary.clone();
    }

    /**
     * @param n the new number
     * @return this stroke with that number
     */
    public SurfaceStroke withOrder(int n) {
        return new SurfaceStroke(surface, points, clothTri, clothBary, n);
    }

    /**
     * Where the stroke is now: a body stroke's points, or a cloth stroke's points on the cloth as it is.
     *
     * @param clothPos #V*3 current cloth positions (ignored for a body stroke; may be null then)
     * @param tri      #F*3 the cloth's triangles (ignored for a body stroke)
     * @param dest     #P*3, receives the points
     * @return dest
     */
    public float[] positions(float[] clothPos, int[] tri, float[] dest) {
        if (clothTri == null) {
            System.arraycopy(points, 0, dest, 0, points.length);
            return dest;
        }
        for (int i = 0; i < clothTri.length; i++) {
            int f = clothTri[i];
            float b1 = clothBary[2 * i], b2 = clothBary[2 * i + 1], b0 = 1 - b1 - b2;
            int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], c = 3 * tri[3 * f + 2];
            for (int k = 0; k < 3; k++) dest[3 * i + k] = b0 * clothPos[a + k] + b1 * clothPos[b + k] + b2 * clothPos[c + k];
        }
        return dest;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof SurfaceStroke s && s.surface == surface && s.order == order && Arrays.equals(s.points, points)
                && Arrays.equals(s.clothTri, clothTri) && Arrays.equals(s.clothBary, clothBary);
    }

    @Override
    public int hashCode() {
        return (surface.hashCode() * 31 + order) * 31 + Arrays.hashCode(points);
    }
}
