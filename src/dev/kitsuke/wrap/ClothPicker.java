package dev.kitsuke.wrap;

import org.joml.Intersectionf;

/**
 * Finds where a ray first meets a cloth mesh (for strokes drawn on a dressed garment, Fig. 3). The
 * cloth moves between picks, so there is no acceleration structure: every triangle is tested (JOML's
 * two-sided ray-triangle test), which takes well under a millisecond for a garment of 10k triangles.
 */
public final class ClothPicker {
    /** Parallel rays and sliver triangles below this determinant are misses. */
    private static final float EPSILON = 1e-9f;

    /** The nearest hit of a pick; reused between picks. */
    public static final class Hit {
        /** Ray parameter of the hit (in units of the ray direction's length). */
        public float t;
        /** The cloth triangle hit, or -1 for a miss. */
        public int tri = -1;
        /** Barycentric of the triangle's second corner. */
        public float b1;
        /** Barycentric of the triangle's third corner. */
        public float b2;
        /** The hit point, metres. */
        public float x;
        /** The hit point. */
        public float y;
        /** The hit point. */
        public float z;
    }

    private ClothPicker() {
    }

    /**
     * The nearest triangle the ray o + t d (t &gt; 0) hits, from either side.
     *
     * @param pos  #V*3 cloth positions
     * @param tri  #F*3 cloth triangles
     * @param ox   ray origin
     * @param oy   ray origin
     * @param oz   ray origin
     * @param dx   ray direction (non-zero)
     * @param dy   ray direction
     * @param dz   ray direction
     * @param dest receives the hit ({@code tri = -1} when there is none)
     * @return whether the ray hits the cloth
     */
    public static boolean pick(float[] pos, int[] tri, float ox, float oy, float oz, float dx, float dy, float dz, Hit dest) {
        dest.tri = -1;
        float best = Float.POSITIVE_INFINITY;
        for (int f = 0; f < tri.length / 3; f++) {
            int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], c = 3 * tri[3 * f + 2];
            float t = Intersectionf.intersectRayTriangle(ox, oy, oz, dx, dy, dz, pos[a], pos[a + 1], pos[a + 2],
                    pos[b], pos[b + 1], pos[b + 2], pos[c], pos[c + 1], pos[c + 2], EPSILON);
            // JOML answers -1 for a miss; a hit must lie ahead of the origin
            if (t > 0 && t < best) {
                best = t;
                dest.tri = f;
            }
        }
        if (dest.tri < 0) return false;
        dest.t = best;
        dest.x = ox + best * dx;
        dest.y = oy + best * dy;
        dest.z = oz + best * dz;
        barycentric(pos, tri, dest);
        return true;
    }

    /** Barycentrics of the hit point in its triangle, from the two edge vectors (Cramer's rule). */
    private static void barycentric(float[] pos, int[] tri, Hit h) {
        int f = h.tri;
        int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], c = 3 * tri[3 * f + 2];
        double ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
        double vx = pos[c] - pos[a], vy = pos[c + 1] - pos[a + 1], vz = pos[c + 2] - pos[a + 2];
        double wx = h.x - pos[a], wy = h.y - pos[a + 1], wz = h.z - pos[a + 2];
        double uu = ux * ux + uy * uy + uz * uz, uv = ux * vx + uy * vy + uz * vz, vv = vx * vx + vy * vy + vz * vz;
        double wu = wx * ux + wy * uy + wz * uz, wv = wx * vx + wy * vy + wz * vz;
        double det = uu * vv - uv * uv;
        double b1 = det > 0 ? (vv * wu - uv * wv) / det : 0, b2 = det > 0 ? (uu * wv - uv * wu) / det : 0;
        // the hit is inside the triangle: clamp the rounding so the point stays on it
        b1 = Math.max(0, Math.min(1, b1));
        b2 = Math.max(0, Math.min(1 - b1, b2));
        h.b1 = (float) b1;
        h.b2 = (float) b2;
    }
}
