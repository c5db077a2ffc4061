package dev.kitsuke.body;

/**
 * What {@link SurfaceTracker} reads per body triangle, packed {@value #STRIDE} floats to a triangle so
 * one step of a walk touches few cache lines: the plane, the altitudes, how steeply each edge
 * neighbour rises above (or drops below) the plane, and the clearance within which a walk is trusted.
 * <p>
 * The slopes let the tracker skip a neighbour that cannot be nearer. Take a query at distance d
 * above a point c inside triangle t, c at distance delta from the edge to the neighbour, and the
 * neighbour's plane rising from that edge with slope m. A point of it at distance s beyond the
 * edge is at least (delta + s)^2 + (d - m s)^2 from the query squared, which is at least d^2
 * whenever delta &gt;= d m. So the neighbour matters only when delta &lt; d m.
 * <p>
 * Layout of triangle t, at {@code STRIDE * t}: unit normal (3), plane offset n . x (1), altitudes,
 * the distance from corner k to the opposite edge (3), for edge k (opposite corner k) the slope up
 * and the slope down of the neighbour across it (6; both &gt;= 0, infinite where the neighbour folds
 * back over the triangle), and the distance within which a walk's answer is trusted on the outer
 * and on the inner side (2): {@link SurfaceTracker#TRUST} times the smallest clearance of its
 * corners ({@link MedialBalls}).
 */
final class TrackerTables {
    /** Floats per triangle. */
    static final int STRIDE = 16;
    static final int NORMAL = 0;
    static final int OFFSET = 3;
    static final int ALTITUDE = 4;
    static final int SLOPE = 7;
    static final int TRUSTED = 13;

    final float[] table;

    TrackerTables(Body body, float[] clearance) {
        float[] p = body.mesh().pos;
        int[] tri = body.mesh().tri;
        float[] n = body.faceNormals();
        int[] across = body.topology().triNeighbors;
        int nf = body.mesh().triangleCount();
        double[] offsets = body.faceOffsets();
        table = new float[STRIDE * nf];
        for (int t = 0; t < nf; t++) {
            double nx = n[3 * t], ny = n[3 * t + 1], nz = n[3 * t + 2];
            int o = STRIDE * t;
            table[o + NORMAL] = n[3 * t];
            table[o + NORMAL + 1] = n[3 * t + 1];
            table[o + NORMAL + 2] = n[3 * t + 2];
            table[o + OFFSET] = (float) offsets[t];
            for (int side = 0; side < 2; side++) {
                float r = Float.POSITIVE_INFINITY;
                for (int k = 0; k < 3; k++) r = Math.min(r, clearance[2 * tri[3 * t + k] + side]);
                table[o + TRUSTED + side] = SurfaceTracker.TRUST * r;
            }
            int[] c = {3 * tri[3 * t], 3 * tri[3 * t + 1], 3 * tri[3 * t + 2]};
            double ux = p[c[1]] - p[c[0]], uy = p[c[1] + 1] - p[c[0] + 1], uz = p[c[1] + 2] - p[c[0] + 2];
            double vx = p[c[2]] - p[c[0]], vy = p[c[2] + 1] - p[c[0] + 1], vz = p[c[2] + 2] - p[c[0] + 2];
            double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
            double area2 = Math.sqrt(cx * cx + cy * cy + cz * cz);
            for (int k = 0; k < 3; k++) {
                int i = c[(k + 1) % 3], j = c[(k + 2) % 3];
                double ex = p[j] - p[i], ey = p[j + 1] - p[i + 1], ez = p[j + 2] - p[i + 2];
                double len = Math.sqrt(ex * ex + ey * ey + ez * ez);
                // rounded down: the altitude bounds a distance from below
                table[o + ALTITUDE + k] = len > 0 ? Math.nextDown((float) (area2 / len)) : 0;
                int g = across[3 * t + k];
                float rise = Float.POSITIVE_INFINITY, drop = Float.POSITIVE_INFINITY;
                if (g >= 0 && area2 > 0 && len > 0) {
                    int far = farCorner(tri, g, tri[3 * t + (k + 1) % 3], tri[3 * t + (k + 2) % 3]);
                    double wx = p[far] - p[i], wy = p[far + 1] - p[i + 1], wz = p[far + 2] - p[i + 2];
                    double h = wx * nx + wy * ny + wz * nz;
                    // across the edge, away from t: n x e points into t for counter-clockwise t
                    double ax = ny * ez - nz * ey, ay = nz * ex - nx * ez, az = nx * ey - ny * ex;
                    // how far the far corner lies beyond the edge's line, in t's plane (n x e has length |e|)
                    double beyond = -(wx * ax + wy * ay + wz * az) / len;
                    if (beyond > 1e-4 * len) {
                        // slopes of the neighbour's plane up and down from t's, a little steeper
                        // for the float rounding of normals and positions
                        rise = Math.nextUp((float) (Math.max(0, h) / beyond) + 1e-6f);
                        drop = Math.nextUp((float) (Math.max(0, -h) / beyond) + 1e-6f);
                    }
                }
                table[o + SLOPE + 2 * k] = rise;
                table[o + SLOPE + 2 * k + 1] = drop;
            }
        }
    }

    /** The corner of triangle g that is neither a nor b, as an offset into pos. */
    private static int farCorner(int[] tri, int g, int a, int b) {
        for (int k = 0; k < 3; k++) {
            int v = tri[3 * g + k];
            if (v != a && v != b) return 3 * v;
        }
        return 3 * tri[3 * g];
    }
}
