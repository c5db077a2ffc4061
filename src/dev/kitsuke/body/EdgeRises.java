package dev.kitsuke.body;

/**
 * Per triangle and edge, how far the neighbour across the edge rises above (or drops below) the
 * triangle's plane, and the triangle's altitudes. {@link SurfaceTracker} uses them to skip a
 * neighbour that cannot be nearer: for a query at distance d above a point c inside triangle t, at
 * distance delta from the edge, a point of the neighbour at height h above t's plane and at least
 * delta across from c is nearer only when delta^2 &lt; 2 d h, and h is at most the rise of the
 * neighbour's far corner.
 * <ul>
 * <li>{@code rises}: #F*6, for edge k (opposite corner k) the rise at {@code 6t+2k} and the drop at
 *     {@code 6t+2k+1} (both &gt;= 0; infinite where the neighbour folds back over the triangle)</li>
 * <li>{@code altitudes}: #F*3, the distance from corner k to the opposite edge</li>
 * </ul>
 */
final class EdgeRises {
    final float[] rises;
    final float[] altitudes;

    EdgeRises(Body body) {
        float[] p = body.mesh().pos;
        int[] tri = body.mesh().tri;
        float[] n = body.faceNormals();
        int[] across = body.topology().triNeighbors;
        int nf = body.mesh().triangleCount();
        rises = new float[6 * nf];
        altitudes = new float[3 * nf];
        for (int t = 0; t < nf; t++) {
            double nx = n[3 * t], ny = n[3 * t + 1], nz = n[3 * t + 2];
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
                altitudes[3 * t + k] = len > 0 ? Math.nextDown((float) (area2 / len)) : 0;
                int g = across[3 * t + k];
                float rise = Float.POSITIVE_INFINITY, drop = Float.POSITIVE_INFINITY;
                if (g >= 0 && area2 > 0 && len > 0) {
                    int far = farCorner(tri, g, tri[3 * t + (k + 1) % 3], tri[3 * t + (k + 2) % 3]);
                    double wx = p[far] - p[i], wy = p[far + 1] - p[i + 1], wz = p[far + 2] - p[i + 2];
                    double h = wx * nx + wy * ny + wz * nz;
                    // across the edge, away from t: n x e points into t for counter-clockwise t
                    double ax = ny * ez - nz * ey, ay = nz * ex - nx * ez, az = nx * ey - ny * ex;
                    boolean beyond = wx * ax + wy * ay + wz * az < 0;
                    if (beyond) {
                        // a micrometre added for the float rounding of normals and positions
                        rise = Math.nextUp((float) Math.max(0, h) + 1e-6f);
                        drop = Math.nextUp((float) Math.max(0, -h) + 1e-6f);
                    }
                }
                rises[6 * t + 2 * k] = rise;
                rises[6 * t + 2 * k + 1] = drop;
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
