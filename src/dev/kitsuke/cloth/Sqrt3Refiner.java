package dev.kitsuke.cloth;

import dev.kitsuke.body.SurfaceTracker;
import java.util.Arrays;

/**
 * Adaptive √3 subdivision (Kobbelt 2000, "√3-Subdivision") of the parts of a cloth whose edges may cut
 * into a strongly curved body (PAPER.md A3, Fig. 14).
 * <p>
 * <b>Where</b>: for an edge AB of length L, with P the tracked body point nearest to A, d = |A - P| and
 * θ the angle at A between AB and A→P, the paper assumes a collision when (d + L) sin θ &lt; L and
 * (d + L) cos θ &lt; L, and the same from B. The test asks whether AB reaches a sphere of radius L
 * touching the body at P (a body whose curvature there is 1/L): the line through A and B passes within
 * L of its centre and the centre's foot on the line lies within the edge. Our reading adds θ &lt; 90°:
 * an edge leaving A away from the body cannot reach the sphere.
 * <p>
 * <b>How</b>: every flagged triangle gets a vertex at its centroid (a 1-to-3 split); an old edge whose
 * two sides were both split at the same generation is flipped so that it joins the two centroids.
 * The adaptive rules: a triangle is split only when no neighbour is of an older generation (otherwise
 * that neighbour is split first, in this round, and the triangle waits), so generations of neighbours
 * differ by at most one; a split triangle's old edge whose other side is not split yet stays unflipped
 * ("pending") until that side is split at the same generation. A pending triangle on the cloth's
 * boundary, when refined again, has its boundary edge split in three instead (Kobbelt's boundary rule:
 * two steps make a 1-to-9 split). Seam edges (their two sides lie in different pieces) are never flipped,
 * so every triangle stays inside one piece. No edge is ever split where it has a second side, so there
 * are no T-junctions and the Euler characteristic is kept.
 * <p>
 * New vertices get per-corner rest coordinates (the same combination of the triangle's corners, in its
 * piece's frame), a position (the same combination of the corners, pushed out to the cloth offset when
 * it lies closer to the body) and a tracked body point; pins are kept.
 */
public final class Sqrt3Refiner {
    /**
     * Limits of the refinement.
     *
     * @param maxLevel      triangles of this generation are not split again, so generations stop there;
     *                      default 3 (edges about 1/5 of the original)
     * @param minEdgeLength no triangle whose longest rest edge is shorter than this is split, metres;
     *                      default 0.003 m
     */
    public record Limits(int maxLevel, float minEdgeLength) {
        /** @return the documented defaults */
        public static Limits defaults() {
            return new Limits(3, 0.003f);
        }
    }

    /**
     * A refined cloth.
     *
     * @param model the new model (the old one when nothing was split)
     * @param state the new state
     * @param split the number of triangles split in this call
     */
    public record Refined(ClothModel model, ClothState state, int split) {
    }

    private Sqrt3Refiner() {
    }

    /**
     * The paper's approximate edge-versus-body test from one end.
     *
     * @return whether edge A-B may cut into a body whose nearest point to A is P
     */
    public static boolean mayCut(float ax, float ay, float az, float bx, float by, float bz, float px, float py, float pz) {
        double ex = bx - ax, ey = by - ay, ez = bz - az, qx = px - ax, qy = py - ay, qz = pz - az;
        double l = Math.sqrt(ex * ex + ey * ey + ez * ez), d = Math.sqrt(qx * qx + qy * qy + qz * qz);
        if (!(l > 0) || !(d > 0)) return false;
        double cos = (ex * qx + ey * qy + ez * qz) / (l * d);
        double sin = Math.sqrt(Math.max(0, 1 - cos * cos));
        return cos > 0 && (d + l) * sin < l && (d + l) * cos < l;
    }

    /**
     * Flags the triangles with an edge that fails {@link #mayCut} from either end (tracked points from the state).
     *
     * @param dest #F receives the flags
     * @return how many are flagged
     */
    public static int flag(ClothModel m, ClothState s, boolean[] dest) {
        Arrays.fill(dest, false);
        float[] p = s.pos, c = s.closest;
        boolean[] cuts = new boolean[m.edgeCount()];
        for (int e = 0; e < m.edgeCount(); e++) {
            int a = 3 * m.edges[2 * e], b = 3 * m.edges[2 * e + 1];
            cuts[e] = mayCut(p[a], p[a + 1], p[a + 2], p[b], p[b + 1], p[b + 2], c[a], c[a + 1], c[a + 2])
                    || mayCut(p[b], p[b + 1], p[b + 2], p[a], p[a + 1], p[a + 2], c[b], c[b + 1], c[b + 2]);
        }
        int n = 0;
        for (int f = 0; f < m.triangleCount(); f++) {
            int[] te = m.topology.triEdges;
            dest[f] = cuts[te[3 * f]] || cuts[te[3 * f + 1]] || cuts[te[3 * f + 2]];
            if (dest[f]) n++;
        }
        return n;
    }

    /**
     * Flags and refines until nothing more is flagged or the limits stop it, for at most {@code rounds} rounds.
     *
     * @param tracker the body's tracker for the new vertices (the state must be tracked)
     * @param offset  cloth offset: new vertices closer to the body are pushed out to it
     * @return the refined cloth, and the total number of triangles split
     */
    public static Refined refine(ClothModel m, ClothState s, SurfaceTracker tracker, float offset, Limits limits, int rounds) {
        int total = 0;
        for (int r = 0; r < rounds; r++) {
            boolean[] flagged = new boolean[m.triangleCount()];
            if (flag(m, s, flagged) == 0) break;
            Refined next = refine(m, s, flagged, tracker, offset, limits);
            if (next.split() == 0) break;
            total += next.split();
            m = next.model();
            s = next.state();
        }
        return new Refined(m, s, total);
    }

    /**
     * One round of adaptive √3 refinement of the given triangles (and of older neighbours they need).
     *
     * @param flagged #F the triangles to refine
     * @param tracker the body's tracker for the new vertices, or null for cloth without a body
     * @param offset  cloth offset (used with a tracker)
     * @return the refined cloth (the inputs are not changed)
     */
    public static Refined refine(ClothModel m, ClothState s, boolean[] flagged, SurfaceTracker tracker, float offset, Limits limits) {
        int nf = m.triangleCount();
        int[] nbr = m.topology.triNeighbors;
        // which triangles may split at all
        boolean[] split = new boolean[nf];
        for (int f = 0; f < nf; f++) split[f] = flagged[f] && splittable(m, f, limits);
        // adaptive rule: a triangle with an older neighbour waits and that neighbour splits instead
        for (boolean changed = true; changed; ) {
            changed = false;
            for (int f = 0; f < nf; f++) {
                if (!split[f]) continue;
                for (int k = 0; k < 3; k++) {
                    int g = nbr[3 * f + k];
                    if (g >= 0 && m.level[g] < m.level[f]) {
                        split[f] = false;
                        if (!split[g]) split[g] = true;
                        changed = true;
                    }
                }
            }
        }
        RefinementBuffer out = new RefinementBuffer(m, s);
        int count = 0;
        for (int f = 0; f < nf; f++) {
            if (!split[f]) {
                out.keep(f);
                continue;
            }
            count++;
            int pc = m.pendingCorner[f];
            if (pc >= 0 && nbr[3 * f + pc] < 0) out.trisect(f, pc);
            else out.splitAtCentroid(f);
        }
        if (count == 0) return new Refined(m, s, 0);
        out.flipMatchedPendingEdges();
        ClothModel model = ClothModel.builder().triangles(out.tri()).restCorners(out.uv()).vertexCount(out.vertexCount())
                .refinement(out.level(), out.pending()).build();
        ClothState state = out.state(model, tracker, offset);
        return new Refined(model, state, count);
    }

    private static boolean splittable(ClothModel m, int f, Limits limits) {
        if (m.level[f] >= limits.maxLevel()) return false;
        float[] uv = m.restUv;
        double longest = 0;
        for (int k = 0; k < 3; k++) {
            int a = 6 * f + 2 * k, b = 6 * f + 2 * ((k + 1) % 3);
            longest = Math.max(longest, Math.hypot(uv[a] - uv[b], uv[a + 1] - uv[b + 1]));
        }
        return longest >= limits.minEdgeLength();
    }
}
