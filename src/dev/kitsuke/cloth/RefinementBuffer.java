package dev.kitsuke.cloth;

import dev.kitsuke.body.SurfaceTracker;
import java.util.Arrays;

/**
 * The growing output of one {@link Sqrt3Refiner} round: triangles with their per-corner rest coordinates,
 * generations and pending corners, and the vertices added to the old ones. Package-private scaffolding.
 */
final class RefinementBuffer {
    private final ClothModel m;
    private final ClothState s;
    private int[] tri;
    private float[] uv;
    private int[] level;
    private int[] pending;
    private int nf;
    /** New vertices: positions #N*3 and the old vertex whose tracked triangle seeds theirs. */
    private float[] newPos = new float[48];
    private int[] newSeed = new int[16];
    private int nv;

    RefinementBuffer(ClothModel m, ClothState s) {
        this.m = m;
        this.s = s;
        int cap = m.triangleCount() + 16;
        tri = new int[cap * 3];
        uv = new float[cap * 6];
        level = new int[cap];
        pending = new int[cap];
    }

    /** Copies triangle f unchanged. */
    void keep(int f) {
        add(m.tri[3 * f], m.tri[3 * f + 1], m.tri[3 * f + 2], m.restUv, 6 * f, m.level[f], m.pendingCorner[f]);
    }

    /** 1-to-3 split at the centroid; each child's old edge (opposite the centroid, corner 2) is pending. */
    void splitAtCentroid(int f) {
        int[] t = m.tri;
        float[] r = m.restUv;
        int o = 6 * f;
        int c = newVertex(t[3 * f], t[3 * f + 1], t[3 * f + 2], 1 / 3f, 1 / 3f);
        float cu = (r[o] + r[o + 2] + r[o + 4]) / 3, cv = (r[o + 1] + r[o + 3] + r[o + 5]) / 3;
        int lv = m.level[f] + 1;
        for (int k = 0; k < 3; k++) {
            int k1 = (k + 1) % 3;
            add3(t[3 * f + k], r[o + 2 * k], r[o + 2 * k + 1], t[3 * f + k1], r[o + 2 * k1], r[o + 2 * k1 + 1], c, cu, cv, lv, 2);
        }
    }

    /**
     * Boundary rule: a pending triangle (centroid c at corner pc) whose old edge A-B lies on the boundary
     * becomes the fan (c, A, P1), (c, P1, P2), (c, P2, B) with P1, P2 at the thirds of A-B.
     */
    void trisect(int f, int pc) {
        int[] t = m.tri;
        float[] r = m.restUv;
        int kc = pc, ka = (pc + 1) % 3, kb = (pc + 2) % 3;
        int c = t[3 * f + kc], a = t[3 * f + ka], b = t[3 * f + kb];
        int o = 6 * f;
        float cu = r[o + 2 * kc], cv = r[o + 2 * kc + 1], au = r[o + 2 * ka], av = r[o + 2 * ka + 1], bu = r[o + 2 * kb], bv = r[o + 2 * kb + 1];
        int p1 = newVertex(a, b, a, 2 / 3f, 1 / 3f), p2 = newVertex(a, b, a, 1 / 3f, 2 / 3f);
        float u1 = au + (bu - au) / 3, v1 = av + (bv - av) / 3, u2 = au + 2 * (bu - au) / 3, v2 = av + 2 * (bv - av) / 3;
        int lv = m.level[f] + 1;
        add3(c, cu, cv, a, au, av, p1, u1, v1, lv, -1);
        add3(c, cu, cv, p1, u1, v1, p2, u2, v2, lv, -1);
        add3(c, cu, cv, p2, u2, v2, b, bu, bv, lv, -1);
    }

    /**
     * Flips every old edge whose two sides are pending triangles of the same generation that agree on
     * the edge's rest corners (not a seam), when both flipped triangles keep a positive rest area. Pairs
     * are found by sorting (edge key, triangle), so the order is fixed.
     */
    void flipMatchedPendingEdges() {
        int nvAll = m.vertexCount + nv;
        long[] keys = new long[nf];
        int nk = 0;
        for (int f = 0; f < nf; f++) {
            int pc = pending[f];
            if (pc < 0) continue;
            int a = tri[3 * f + (pc + 1) % 3], b = tri[3 * f + (pc + 2) % 3];
            keys[nk++] = ((long) Math.min(a, b) * nvAll + Math.max(a, b)) * nf + f;
        }
        Arrays.sort(keys, 0, nk);
        for (int i = 0; i + 1 < nk; i++) {
            long e0 = keys[i] / nf, e1 = keys[i + 1] / nf;
            if (e0 != e1) continue;
            int f = (int) (keys[i] % nf), g = (int) (keys[i + 1] % nf);
            if (level[f] == level[g] && flip(f, g)) i++;
        }
    }

    /** Replaces (A, B, c1) and (B, A, c2) by (A, c2, c1) and (c2, B, c1) when that is valid in rest space. */
    private boolean flip(int f, int g) {
        int pf = pending[f], pg = pending[g];
        int c1 = tri[3 * f + pf], a = tri[3 * f + (pf + 1) % 3], b = tri[3 * f + (pf + 2) % 3];
        int c2 = tri[3 * g + pg];
        // g must run the edge the other way, B then A
        if (tri[3 * g + (pg + 1) % 3] != b || tri[3 * g + (pg + 2) % 3] != a) return false;
        float[] ua = corner(f, (pf + 1) % 3), ub = corner(f, (pf + 2) % 3), uc1 = corner(f, pf);
        float[] ga = corner(g, (pg + 2) % 3), gb = corner(g, (pg + 1) % 3), uc2 = corner(g, pg);
        // a seam: the pieces disagree on the edge's rest corners, and a flipped triangle would span both
        if (!Arrays.equals(ua, ga) || !Arrays.equals(ub, gb)) return false;
        if (!(area2(ua, uc2, uc1) > 0 && area2(uc2, ub, uc1) > 0)) return false;
        int lv = level[f];
        set(f, a, ua, c2, uc2, c1, uc1, lv);
        set(g, c2, uc2, b, ub, c1, uc1, lv);
        return true;
    }

    private float[] corner(int f, int k) {
        return new float[] {uv[6 * f + 2 * k], uv[6 * f + 2 * k + 1]};
    }

    private static double area2(float[] p, float[] q, float[] r) {
        return (double) (q[0] - p[0]) * (r[1] - p[1]) - (double) (q[1] - p[1]) * (r[0] - p[0]);
    }

    private void set(int f, int a, float[] ua, int b, float[] ub, int c, float[] uc, int lv) {
        tri[3 * f] = a;
        tri[3 * f + 1] = b;
        tri[3 * f + 2] = c;
        uv[6 * f] = ua[0];
        uv[6 * f + 1] = ua[1];
        uv[6 * f + 2] = ub[0];
        uv[6 * f + 3] = ub[1];
        uv[6 * f + 4] = uc[0];
        uv[6 * f + 5] = uc[1];
        level[f] = lv;
        pending[f] = -1;
    }

    /** A new vertex at wa*a + wb*b + (1 - wa - wb)*c of the old vertices' positions; returns its index. */
    private int newVertex(int a, int b, int c, float wa, float wb) {
        if (3 * nv + 3 > newPos.length) {
            newPos = Arrays.copyOf(newPos, newPos.length * 2);
            newSeed = Arrays.copyOf(newSeed, newSeed.length * 2);
        }
        float wc = 1 - wa - wb;
        float[] p = s.pos;
        for (int k = 0; k < 3; k++) newPos[3 * nv + k] = wa * p[3 * a + k] + wb * p[3 * b + k] + wc * p[3 * c + k];
        newSeed[nv] = a;
        return m.vertexCount + nv++;
    }

    private void add3(int a, float au, float av, int b, float bu, float bv, int c, float cu, float cv, int lv, int pc) {
        grow();
        tri[3 * nf] = a;
        tri[3 * nf + 1] = b;
        tri[3 * nf + 2] = c;
        float[] r = {au, av, bu, bv, cu, cv};
        System.arraycopy(r, 0, uv, 6 * nf, 6);
        level[nf] = lv;
        pending[nf] = pc;
        nf++;
    }

    private void add(int a, int b, int c, float[] r, int o, int lv, int pc) {
        grow();
        tri[3 * nf] = a;
        tri[3 * nf + 1] = b;
        tri[3 * nf + 2] = c;
        System.arraycopy(r, o, uv, 6 * nf, 6);
        level[nf] = lv;
        pending[nf] = pc;
        nf++;
    }

    private void grow() {
        if (nf < level.length) return;
        int cap = level.length * 2;
        tri = Arrays.copyOf(tri, cap * 3);
        uv = Arrays.copyOf(uv, cap * 6);
        level = Arrays.copyOf(level, cap);
        pending = Arrays.copyOf(pending, cap);
    }

    int[] tri() {
        return Arrays.copyOf(tri, nf * 3);
    }

    float[] uv() {
        return Arrays.copyOf(uv, nf * 6);
    }

    int[] level() {
        return Arrays.copyOf(level, nf);
    }

    int[] pending() {
        return Arrays.copyOf(pending, nf);
    }

    int vertexCount() {
        return m.vertexCount + nv;
    }

    /**
     * The state of the refined cloth: old vertices as they were, new ones at their interpolated positions,
     * tracked from a neighbour's body triangle and pushed out to the cloth offset, unpinned.
     */
    ClothState state(ClothModel model, SurfaceTracker tracker, float offset) {
        int n0 = m.vertexCount, n = n0 + nv;
        ClothState out = new ClothState(n);
        System.arraycopy(s.pos, 0, out.pos, 0, 3 * n0);
        System.arraycopy(newPos, 0, out.pos, 3 * n0, 3 * nv);
        System.arraycopy(s.bodyTri, 0, out.bodyTri, 0, n0);
        System.arraycopy(s.closest, 0, out.closest, 0, 3 * n0);
        System.arraycopy(s.normal, 0, out.normal, 0, 3 * n0);
        System.arraycopy(s.trackedAt, 0, out.trackedAt, 0, 3 * n0);
        System.arraycopy(s.pinned, 0, out.pinned, 0, n0);
        System.arraycopy(s.contact, 0, out.contact, 0, n0);
        if (tracker == null || !s.tracked()) return out;
        float[] p = out.pos;
        for (int v = n0; v < n; v++) {
            out.bodyTri[v] = s.bodyTri[newSeed[v - n0]];
            tracker.updateOne(p, v, out.bodyTri, out.closest, out.normal);
            int i = 3 * v;
            System.arraycopy(p, i, out.trackedAt, i, 3);
            float nx = out.normal[i], ny = out.normal[i + 1], nz = out.normal[i + 2];
            float d = (p[i] - out.closest[i]) * nx + (p[i + 1] - out.closest[i + 1]) * ny + (p[i + 2] - out.closest[i + 2]) * nz;
            if (d < offset) {
                p[i] = out.closest[i] + offset * nx;
                p[i + 1] = out.closest[i + 1] + offset * ny;
                p[i + 2] = out.closest[i + 2] + offset * nz;
            }
        }
        out.markTrackedAsRecorded();
        return out;
    }
}
