package dev.kitsuke.body;

import java.util.stream.IntStream;

/**
 * The shrinking-ball estimate of the medial axis (Ma, Bae, Choi, Wu 2012), per vertex and side: the
 * radius of the largest ball that touches the surface at the vertex, centred along its normal, and
 * holds no surface point other than the vertex's own fan of triangles. (The fan is left out: on a
 * discrete surface a neighbouring face tilted above the tangent plane would shrink every ball to
 * nothing, while a walk over the fan finds the nearest point there anyway.) Such a ball marks
 * where {@link SurfaceTracker} can trust a local walk: no distant part of the body reaches into it.
 */
final class MedialBalls {
    /** Radii are capped here: a point farther from the body than a fraction of this gets an exact query. */
    static final float MAX_RADIUS = 0.12f;
    private static final int MAX_STEPS = 40;

    private MedialBalls() {
    }

    /**
     * Computes every vertex independently (in parallel; each result depends on its vertex alone, so
     * the output is the same on any number of threads).
     *
     * @param body    the body
     * @param normals #V*3 outward unit vertex normals
     * @return #V*2: outer-side radius, inner-side radius of each vertex (0 for a vertex without a normal)
     */
    static float[] radii(Body body, float[] normals) {
        float[] p = body.mesh().pos;
        int nv = body.mesh().vertexCount();
        float[] r = new float[2 * nv];
        IntStream.range(0, nv).parallel().forEach(v -> {
            double nx = normals[3 * v], ny = normals[3 * v + 1], nz = normals[3 * v + 2];
            if (nx == 0 && ny == 0 && nz == 0) return;
            SurfacePoint s = new SurfacePoint();
            r[2 * v] = shrink(body, v, p[3 * v], p[3 * v + 1], p[3 * v + 2], nx, ny, nz, s);
            r[2 * v + 1] = shrink(body, v, p[3 * v], p[3 * v + 1], p[3 * v + 2], -nx, -ny, -nz, s);
        });
        return r;
    }

    private static float shrink(Body body, int v, double vx, double vy, double vz, double mx, double my, double mz, SurfacePoint s) {
        int[] tri = body.mesh().tri;
        double r = MAX_RADIUS;
        for (int step = 0; step < MAX_STEPS; step++) {
            double cx = vx + r * mx, cy = vy + r * my, cz = vz + r * mz;
            s.bestD2 = r * r;
            s.tri = -1;
            body.bvh.nearestAwayFrom(0, cx, cy, cz, tri, v, s);
            // empty: nothing but the vertex's own fan is nearer to the centre than the vertex
            if (s.tri < 0) break;
            body.finish((float) cx, (float) cy, (float) cz, s);
            double wx = s.x - vx, wy = s.y - vy, wz = s.z - vz;
            double denom = 2 * (wx * mx + wy * my + wz * mz);
            if (!(denom > 0)) return 0;
            // the ball tangent at the vertex that passes through the intruding point
            double next = (wx * wx + wy * wy + wz * wz) / denom;
            if (!(next < r)) break;
            r = next * (1 - 1e-6);
            if (r < 1e-6) return 0;
        }
        return (float) r;
    }
}
