package dev.kitsuke.body;

/**
 * Static kernels on single triangles, in double precision: closest point (with the nearest
 * feature), ray and segment intersection, solid angle. Triangles come as 9 packed floats
 * {@code ax ay az bx by bz cx cy cz} at an offset.
 */
final class Triangles {
    /** Nearest feature: the face's interior. */
    static final int FACE = 0;
    /** Nearest feature: corner k is {@code VERTEX + k}. */
    static final int VERTEX = 1;
    /** Nearest feature: the edge opposite corner k is {@code EDGE + k}. */
    static final int EDGE = 4;
    /** Barycentric slack of the ray test. */
    private static final double SLACK = 1e-9;

    private Triangles() {
    }

    /**
     * Closest point of a triangle to p (Ericson, Real-Time Collision Detection 5.1.5). Writes the
     * barycentrics of corners 1 and 2 into {@code s.su}, {@code s.sv} and the feature into
     * {@code s.sfeature}.
     *
     * @param t  packed triangles
     * @param o  offset of the triangle's 9 floats
     * @param px query point
     * @param py query point
     * @param pz query point
     * @param s  receives the scratch result
     * @return the squared distance
     */
    static double closest(float[] t, int o, double px, double py, double pz, SurfacePoint s) {
        double ax = t[o], ay = t[o + 1], az = t[o + 2];
        double abx = t[o + 3] - ax, aby = t[o + 4] - ay, abz = t[o + 5] - az;
        double acx = t[o + 6] - ax, acy = t[o + 7] - ay, acz = t[o + 8] - az;
        double apx = px - ax, apy = py - ay, apz = pz - az;
        double d1 = abx * apx + aby * apy + abz * apz, d2 = acx * apx + acy * apy + acz * apz;
        double bu, bv;
        int f;
        // corner and edge regions first (Voronoi regions of the features), then the face
        if (d1 <= 0 && d2 <= 0) {
            bu = 0;
            bv = 0;
            f = VERTEX;
        } else {
            double bpx = apx - abx, bpy = apy - aby, bpz = apz - abz;
            double d3 = abx * bpx + aby * bpy + abz * bpz, d4 = acx * bpx + acy * bpy + acz * bpz;
            double cpx = apx - acx, cpy = apy - acy, cpz = apz - acz;
            double d5 = abx * cpx + aby * cpy + abz * cpz, d6 = acx * cpx + acy * cpy + acz * cpz;
            double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
            if (d3 >= 0 && d4 <= d3) {
                bu = 1;
                bv = 0;
                f = VERTEX + 1;
            } else if (d6 >= 0 && d5 <= d6) {
                bu = 0;
                bv = 1;
                f = VERTEX + 2;
            } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {
                bu = d1 / (d1 - d3);
                bv = 0;
                f = EDGE + 2;
            } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {
                bu = 0;
                bv = d2 / (d2 - d6);
                f = EDGE + 1;
            } else if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
                bv = (d4 - d3) / ((d4 - d3) + (d5 - d6));
                bu = 1 - bv;
                f = EDGE;
            } else {
                double sum = va + vb + vc;
                if (!(sum > 0)) return closestOnEdges(t, o, px, py, pz, s);
                bu = vb / sum;
                bv = vc / sum;
                f = FACE;
            }
        }
        s.su = bu;
        s.sv = bv;
        s.sfeature = f;
        double qx = ax + abx * bu + acx * bv - px, qy = ay + aby * bu + acy * bv - py, qz = az + abz * bu + acz * bv - pz;
        return qx * qx + qy * qy + qz * qz;
    }

    /** A degenerate (zero-area) triangle: the nearest of its three edges. */
    private static double closestOnEdges(float[] t, int o, double px, double py, double pz, SurfacePoint s) {
        double best = Double.POSITIVE_INFINITY;
        for (int k = 0; k < 3; k++) {
            int i = o + 3 * ((k + 1) % 3), j = o + 3 * ((k + 2) % 3);
            double ex = t[j] - t[i], ey = t[j + 1] - t[i + 1], ez = t[j + 2] - t[i + 2];
            double len2 = ex * ex + ey * ey + ez * ez;
            double a = len2 > 0 ? ((px - t[i]) * ex + (py - t[i + 1]) * ey + (pz - t[i + 2]) * ez) / len2 : 0;
            a = Math.max(0, Math.min(1, a));
            double qx = t[i] + a * ex - px, qy = t[i + 1] + a * ey - py, qz = t[i + 2] + a * ez - pz;
            double d2 = qx * qx + qy * qy + qz * qz;
            if (d2 < best) {
                best = d2;
                // barycentrics of corners 1 and 2 for the point on edge (k+1, k+2)
                s.su = k == 0 ? 1 - a : k == 2 ? a : 0;
                s.sv = k == 0 ? a : k == 1 ? 1 - a : 0;
                s.sfeature = EDGE + k;
            }
        }
        return best;
    }

    /**
     * Ray or segment against a triangle (Moller-Trumbore, no culling).
     *
     * @param t  packed triangles
     * @param o  offset of the triangle
     * @param ox origin
     * @param oy origin
     * @param oz origin
     * @param dx direction (any length)
     * @param dy direction
     * @param dz direction
     * @return the parameter of the hit, NaN when there is none; positive or negative infinity never
     */
    static double intersect(float[] t, int o, double ox, double oy, double oz, double dx, double dy, double dz) {
        double ax = t[o], ay = t[o + 1], az = t[o + 2];
        double e1x = t[o + 3] - ax, e1y = t[o + 4] - ay, e1z = t[o + 5] - az;
        double e2x = t[o + 6] - ax, e2y = t[o + 7] - ay, e2z = t[o + 8] - az;
        double px = dy * e2z - dz * e2y, py = dz * e2x - dx * e2z, pz = dx * e2y - dy * e2x;
        double det = e1x * px + e1y * py + e1z * pz;
        if (det == 0) return Double.NaN;
        double inv = 1 / det;
        double sx = ox - ax, sy = oy - ay, sz = oz - az;
        double u = (sx * px + sy * py + sz * pz) * inv;
        // a hair of slack, so a ray through an edge or vertex cannot slip between two triangles
        // (the duplicate hits this gives are merged by the caller)
        if (u < -SLACK || u > 1 + SLACK) return Double.NaN;
        double qx = sy * e1z - sz * e1y, qy = sz * e1x - sx * e1z, qz = sx * e1y - sy * e1x;
        double v = (dx * qx + dy * qy + dz * qz) * inv;
        if (v < -SLACK || u + v > 1 + SLACK) return Double.NaN;
        return (e2x * qx + e2y * qy + e2z * qz) * inv;
    }

    /**
     * Whether a direction meets the triangle's front (outer) side, i.e. d . n &lt; 0.
     *
     * @param t  packed triangles
     * @param o  offset of the triangle
     * @param dx direction
     * @param dy direction
     * @param dz direction
     * @return true when entering
     */
    static boolean entering(float[] t, int o, double dx, double dy, double dz) {
        double e1x = t[o + 3] - t[o], e1y = t[o + 4] - t[o + 1], e1z = t[o + 5] - t[o + 2];
        double e2x = t[o + 6] - t[o], e2y = t[o + 7] - t[o + 1], e2z = t[o + 8] - t[o + 2];
        double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
        return dx * nx + dy * ny + dz * nz < 0;
    }

    /**
     * Signed solid angle of the triangle seen from p (Van Oosterom and Strackee), positive when p is
     * on the triangle's back (inner) side.
     *
     * @param t  packed triangles
     * @param o  offset of the triangle
     * @param px point
     * @param py point
     * @param pz point
     * @return the solid angle, in [-2 pi, 2 pi]
     */
    static double solidAngle(float[] t, int o, double px, double py, double pz) {
        double ax = t[o] - px, ay = t[o + 1] - py, az = t[o + 2] - pz;
        double bx = t[o + 3] - px, by = t[o + 4] - py, bz = t[o + 5] - pz;
        double cx = t[o + 6] - px, cy = t[o + 7] - py, cz = t[o + 8] - pz;
        double la = Math.sqrt(ax * ax + ay * ay + az * az);
        double lb = Math.sqrt(bx * bx + by * by + bz * bz);
        double lc = Math.sqrt(cx * cx + cy * cy + cz * cz);
        double det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx);
        double den = la * lb * lc + (ax * bx + ay * by + az * bz) * lc + (ax * cx + ay * cy + az * cz) * lb
                + (bx * cx + by * cy + bz * cz) * la;
        return 2 * Math.atan2(det, den);
    }
}
