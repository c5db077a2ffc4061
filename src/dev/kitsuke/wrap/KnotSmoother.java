package dev.kitsuke.wrap;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.EdgeGraph;
import dev.kitsuke.cloth.Relaxer;
import java.util.Arrays;

/**
 * Undoes knots: small patches where the cloth is crumpled into itself, some edges far stretched and
 * others far squeezed (the armpit, where the sleeve's underside, the sleeve cap and the side seam meet).
 * The relaxation alone does not undo them: its shape matching pulls each tangled triangle toward a rest
 * shape that its tangled neighbours undo again. Each round finds the vertices of the edges strained
 * beyond {@link #KNOT_STRAIN}, widens that set by a few rings of neighbours, and smooths it (each vertex
 * to the mean of its neighbours; the ring outside and the cloth's free edges held), which leaves an
 * untangled membrane spanning the knot's healthy surroundings; then puts any vertex that smoothing left
 * inside the body back at the offset outside, and relaxes the whole cloth so the membrane takes its
 * rest lengths again.
 */
final class KnotSmoother {
    /** An edge strained beyond this (either way) marks a knot: the quality bar's maximum strain. */
    static final double KNOT_STRAIN = 0.10;

    private KnotSmoother() {
    }

    /**
     * Smooths the knots of a relaxed cloth, in rounds, until none is left or the rounds are done.
     *
     * @param model      the cloth
     * @param state      its state (changed in place; pinned vertices stay)
     * @param body       the body (smoothed vertices are kept outside it), or null for cloth in free space
     * @param relaxer    the cloth's relaxer
     * @param offset     distance kept from the body, metres
     * @param rings      rings of neighbours added around the strained edges' vertices
     * @param rounds     rounds at most
     * @param smoothing  smoothing sweeps per round
     * @param iterations relaxation iterations per round
     * @return the edges strained beyond {@link #KNOT_STRAIN} at the last check
     */
    static int smooth(ClothModel model, ClothState state, Body body, Relaxer relaxer, float offset, int rings, int rounds,
                      int smoothing, int iterations) {
        int nv = model.vertexCount, ne = model.edgeCount();
        int[] e = model.edges;
        // neighbours of each vertex: nbr[start[v] .. start[v+1])
        EdgeGraph graph = EdgeGraph.of(model);
        int[] start = graph.start, nbr = graph.neighbor;
        // vertices on the cloth's free edges stay out of the smoothing: averaged, an edge would pull in
        boolean[] rim = new boolean[nv];
        for (int i = 0; i < ne; i++) {
            if (model.edgeTris[2 * i + 1] < 0) rim[e[2 * i]] = rim[e[2 * i + 1]] = true;
        }
        float[] p = state.pos;
        float[] was = new float[p.length];
        boolean[] knot = new boolean[nv], wider = new boolean[nv];
        SurfacePoint sp = new SurfacePoint();
        int strained;
        for (int round = 0; ; round++) {
            strained = mark(model, p, knot, KNOT_STRAIN);
            if (strained == 0 || round == rounds) return strained;
            for (int r = 0; r < rings; r++) {
                System.arraycopy(knot, 0, wider, 0, nv);
                for (int v = 0; v < nv; v++) {
                    if (!knot[v]) continue;
                    for (int i = start[v]; i < start[v + 1]; i++) wider[nbr[i]] = true;
                }
                System.arraycopy(wider, 0, knot, 0, nv);
            }
            // smoothing sweeps (Jacobi), the vertices outside the knot held
            for (int sweep = 0; sweep < smoothing; sweep++) {
                System.arraycopy(p, 0, was, 0, p.length);
                for (int v = 0; v < nv; v++) {
                    if (!knot[v] || state.pinned[v] || rim[v]) continue;
                    double x = 0, y = 0, z = 0;
                    for (int i = start[v]; i < start[v + 1]; i++) {
                        int w = nbr[i];
                        x += was[3 * w];
                        y += was[3 * w + 1];
                        z += was[3 * w + 2];
                    }
                    int n = start[v + 1] - start[v];
                    p[3 * v] = (float) (x / n);
                    p[3 * v + 1] = (float) (y / n);
                    p[3 * v + 2] = (float) (z / n);
                }
            }
            if (body != null) {
                for (int v = 0; v < nv; v++) {
                    if (knot[v] && !state.pinned[v]) pushOut(body, state, v, offset, sp);
                }
            }
            relaxer.relax(state, iterations);
        }
    }

    /** The edges strained beyond {@link #KNOT_STRAIN}: how many. */
    static int strainedEdges(ClothModel model, float[] p) {
        return mark(model, p, new boolean[model.vertexCount], KNOT_STRAIN);
    }

    /** Marks the vertices of the edges strained beyond limit (either way) in knot; returns how many edges. */
    private static int mark(ClothModel model, float[] p, boolean[] knot, double limit) {
        Arrays.fill(knot, false);
        int strained = 0;
        for (int i = 0; i < model.edgeCount(); i++) {
            int a = model.edges[2 * i], b = model.edges[2 * i + 1];
            double dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
            double strain = Math.sqrt(dx * dx + dy * dy + dz * dz) / model.restLength[i] - 1;
            if (!(Math.abs(strain) <= limit)) {
                knot[a] = knot[b] = true;
                strained++;
            }
        }
        return strained;
    }

    /** Puts vertex v at the offset from the body when it lies inside or closer, and seeds its tracking there. */
    private static void pushOut(Body body, ClothState state, int v, float offset, SurfacePoint sp) {
        SeamSewer.pushOut(body, state.pos, v, offset, sp);
        state.bodyTri[v] = sp.tri;
    }
}
