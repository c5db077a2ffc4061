package dev.kitsuke.wrap;

import dev.kitsuke.mesh.MeshTopology;
import java.util.PriorityQueue;

/**
 * Grows a partly placed cloth triangle by triangle around the placed part (PAPER.md A1 step 3).
 * <p>
 * A triangle becomes ready when it shares an edge AB with a placed triangle ABD. Ready triangles are
 * taken in order of rest (pattern) distance from the first placed cloth, so the front advances
 * evenly. The third vertex C of a ready triangle is put where the rest triangle ABC lands when it is
 * unfolded about AB into the plane of ABD, on the far side from D ({@link GrowthMode#FROM_CLOTH}), or
 * is then dropped onto the body ({@link GrowthMode#ALONG_BODY}). Every {@code ringWidth} metres of
 * advance the listener may relax the placed part.
 */
public final class ClothGrower {
    /** Puts a newly placed vertex against the body. */
    @FunctionalInterface
    public interface Projector {
        /**
         * @param pos        #V*3 positions; vertex {@code v} was just placed and may be moved
         * @param v          the vertex
         * @param ontoSurface true: put it on the surface (at the cloth offset); false: only push it out
         */
        void project(float[] pos, int v, boolean ontoSurface);
    }

    /** Told after each ring of growth. */
    @FunctionalInterface
    public interface RingListener {
        /**
         * @param placedTri    #F, the triangles placed so far
         * @param placedVertex #V, the vertices placed so far
         * @param placed       how many triangles are placed
         * @return false to stop growing (cancel)
         */
        boolean ring(boolean[] placedTri, boolean[] placedVertex, int placed);
    }

    private ClothGrower() {
    }

    /**
     * Grows the placed part over every triangle connected to it.
     *
     * @param tri          #F*3 triangles
     * @param cornerUv     #F*6 rest coordinates of each triangle's corners (metres)
     * @param topo         the topology of {@code tri}
     * @param pos          #V*3 positions: valid for placed vertices; written for the others
     * @param placedVertex #V, in: vertices placed under strokes; out: every placed vertex
     * @param placedTri    #F, in: triangles placed under strokes; out: every placed triangle
     * @param mode         how new vertices go
     * @param ringWidth    rest distance between two calls of the listener (metres, &gt; 0)
     * @param projector    collision for new vertices
     * @param listener     relaxation between rings, or null
     * @return the number of placed triangles, or -1 when the listener cancelled
     */
    public static int grow(int[] tri, float[] cornerUv, MeshTopology topo, float[] pos, boolean[] placedVertex,
                           boolean[] placedTri, GrowthMode mode, double ringWidth, Projector projector, RingListener listener) {
        int nf = tri.length / 3;
        double[] dist = RestDistance.fromVertices(tri, cornerUv, topo, placedVertex, new double[placedVertex.length]);
        // ready triangles by the rest distance of their farthest vertex; ties broken by index (deterministic)
        PriorityQueue<long[]> ready = new PriorityQueue<>((p, q) -> p[0] != q[0] ? Long.compare(p[0], q[0]) : Long.compare(p[1], q[1]));
        boolean[] queued = new boolean[nf];
        int placed = 0;
        for (int f = 0; f < nf; f++) {
            if (!placedTri[f]) continue;
            placed++;
            for (int k = 0; k < 3; k++) enqueue(topo.triNeighbors[3 * f + k], tri, dist, placedTri, queued, ready);
        }
        double nextRing = ringWidth;
        double[] scratch = new double[3];
        while (!ready.isEmpty()) {
            long[] top = ready.poll();
            int f = (int) top[1];
            double d = Double.longBitsToDouble(top[0]);
            if (listener != null && d > nextRing) {
                while (nextRing < d) nextRing += ringWidth;
                if (!listener.ring(placedTri, placedVertex, placed)) return -1;
            }
            placeThird(f, tri, cornerUv, topo, pos, placedVertex, placedTri, mode, projector, scratch);
            placedTri[f] = true;
            placed++;
            for (int k = 0; k < 3; k++) enqueue(topo.triNeighbors[3 * f + k], tri, dist, placedTri, queued, ready);
        }
        if (listener != null && !listener.ring(placedTri, placedVertex, placed)) return -1;
        return placed;
    }

    private static void enqueue(int g, int[] tri, double[] dist, boolean[] placedTri, boolean[] queued, PriorityQueue<long[]> ready) {
        if (g < 0 || placedTri[g] || queued[g]) return;
        queued[g] = true;
        double key = Math.max(dist[tri[3 * g]], Math.max(dist[tri[3 * g + 1]], dist[tri[3 * g + 2]]));
        // non-negative doubles order like their bit patterns
        ready.add(new long[] {Double.doubleToLongBits(key), g});
    }

    /** Places the vertex of f that is not yet placed, unfolding f about an edge it shares with a placed triangle. */
    private static void placeThird(int f, int[] tri, float[] cornerUv, MeshTopology topo, float[] pos, boolean[] placedVertex,
                                   boolean[] placedTri, GrowthMode mode, Projector projector, double[] scratch) {
        for (int k = 0; k < 3; k++) {
            int g = topo.triNeighbors[3 * f + k];
            if (g < 0 || !placedTri[g]) continue;
            // the shared edge is opposite corner k: A = corner k+1, B = corner k+2, C = corner k
            int ia = (k + 1) % 3, ib = (k + 2) % 3;
            int a = tri[3 * f + ia], b = tri[3 * f + ib], cv = tri[3 * f + k];
            if (placedVertex[cv]) return;
            int d = tri[3 * g] + tri[3 * g + 1] + tri[3 * g + 2] - a - b;
            unfold(pos, a, b, d, cornerUv, 6 * f, ia, ib, k, scratch);
            pos[3 * cv] = (float) scratch[0];
            pos[3 * cv + 1] = (float) scratch[1];
            pos[3 * cv + 2] = (float) scratch[2];
            placedVertex[cv] = true;
            projector.project(pos, cv, mode == GrowthMode.ALONG_BODY);
            return;
        }
        // reached through vertices only (not across an edge): every vertex is already placed
    }

    /**
     * Where the rest triangle's corner C goes when the triangle is unfolded about AB into the plane of
     * the placed triangle ABD, on the far side from D (the cloth continued flat, like paper).
     *
     * @param pos  #V*3 positions of A, B, D
     * @param a    vertex A
     * @param b    vertex B
     * @param d    vertex D (the placed neighbour's third vertex)
     * @param uv   rest corner coordinates, #F*6
     * @param base 6*f, the triangle's offset into {@code uv}
     * @param ia   corner of A
     * @param ib   corner of B
     * @param ic   corner of C
     * @param dest at least 3 doubles, receives C
     * @return dest
     */
    static double[] unfold(float[] pos, int a, int b, int d, float[] uv, int base, int ia, int ib, int ic, double[] dest) {
        double ux = uv[base + 2 * ib] - uv[base + 2 * ia], uy = uv[base + 2 * ib + 1] - uv[base + 2 * ia + 1];
        double wx = uv[base + 2 * ic] - uv[base + 2 * ia], wy = uv[base + 2 * ic + 1] - uv[base + 2 * ia + 1];
        double rest2 = ux * ux + uy * uy;
        double along = (ux * wx + uy * wy) / rest2;
        double height = Math.abs(ux * wy - uy * wx) / Math.sqrt(rest2);
        double ax = pos[3 * a], ay = pos[3 * a + 1], az = pos[3 * a + 2];
        double ex = pos[3 * b] - ax, ey = pos[3 * b + 1] - ay, ez = pos[3 * b + 2] - az;
        double dx = pos[3 * d] - ax, dy = pos[3 * d + 1] - ay, dz = pos[3 * d + 2] - az;
        // normal of ABD, then the in-plane direction perpendicular to AB, away from D
        double nx = ey * dz - ez * dy, ny = ez * dx - ex * dz, nz = ex * dy - ey * dx;
        double qx = ny * ez - nz * ey, qy = nz * ex - nx * ez, qz = nx * ey - ny * ex;
        double ql = Math.sqrt(qx * qx + qy * qy + qz * qz);
        if (ql < 1e-18) {
            // D lies on AB: no plane to unfold out of; continue along any perpendicular
            double[] perp = anyPerpendicular(ex, ey, ez);
            qx = perp[0];
            qy = perp[1];
            qz = perp[2];
            ql = 1;
        }
        double side = qx * dx + qy * dy + qz * dz > 0 ? -1 : 1;
        qx *= side / ql;
        qy *= side / ql;
        qz *= side / ql;
        dest[0] = ax + along * ex + height * qx;
        dest[1] = ay + along * ey + height * qy;
        dest[2] = az + along * ez + height * qz;
        return dest;
    }

    private static double[] anyPerpendicular(double x, double y, double z) {
        double[] p = Math.abs(x) < 0.9 * Math.sqrt(x * x + y * y + z * z) ? new double[] {0, -z, y} : new double[] {-y, x, 0};
        double l = Math.sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
        if (l == 0) return new double[] {0, 1, 0};
        for (int i = 0; i < 3; i++) p[i] /= l;
        return p;
    }
}
