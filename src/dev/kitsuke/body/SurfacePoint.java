package dev.kitsuke.body;

/**
 * A point on the body surface: a mutable holder that queries fill and callers reuse.
 */
public final class SurfacePoint {
    /** The body triangle the point lies on. */
    public int tri = -1;
    /** Barycentric coordinate of corner 0 of {@link #tri}. */
    public float u;
    /** Barycentric coordinate of corner 1 of {@link #tri}. */
    public float v;
    /** Barycentric coordinate of corner 2 of {@link #tri}. */
    public float w;
    /** The point, metres. */
    public float x;
    /** The point, metres. */
    public float y;
    /** The point, metres. */
    public float z;
    /**
     * Outward unit normal to use for the inside/outside sign at this point: the pseudo-normal of the
     * nearest feature (the face's normal, the mean of an edge's two face normals, or a vertex's
     * angle-weighted normal), so the sign of (query - point) . normal is right even at edges and corners.
     */
    public float nx;
    /** See {@link #nx}. */
    public float ny;
    /** See {@link #nx}. */
    public float nz;
    /** Distance from the query point to the point, metres. */
    public float distance;

    /** Squared distance of the best candidate so far, during a query. */
    double bestD2;
    /** Barycentrics of corners 1 and 2 of the best candidate, in double. */
    double bu;
    /** See {@link #bu}. */
    double bv;
    /** Nearest feature of the best candidate: {@link Triangles#FACE}, vertex or edge code. */
    int feature;
    /** Scratch barycentrics of the last triangle test (corners 1 and 2). */
    double su;
    /** See {@link #su}. */
    double sv;
    /** Feature of the last triangle test. */
    int sfeature;

    /**
     * Copies another point into this one.
     *
     * @param o the point to copy
     * @return this
     */
    public SurfacePoint set(SurfacePoint o) {
        tri = o.tri;
        u = o.u;
        v = o.v;
        w = o.w;
        x = o.x;
        y = o.y;
        z = o.z;
        nx = o.nx;
        ny = o.ny;
        nz = o.nz;
        distance = o.distance;
        bestD2 = o.bestD2;
        bu = o.bu;
        bv = o.bv;
        feature = o.feature;
        return this;
    }

    /**
     * Whether a query point lies on the outer side of the surface here, by the pseudo-normal.
     *
     * @param qx query point
     * @param qy query point
     * @param qz query point
     * @return true when (q - point) . normal &gt; 0
     */
    public boolean outside(float qx, float qy, float qz) {
        return (qx - x) * nx + (qy - y) * ny + (qz - z) * nz > 0;
    }

    @Override
    public String toString() {
        return "SurfacePoint[tri=" + tri + ", point=(" + x + ", " + y + ", " + z + "), distance=" + distance + "]";
    }
}
