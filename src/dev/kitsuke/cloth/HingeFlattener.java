package dev.kitsuke.cloth;

/**
 * The bending phase of a {@link Relaxer} iteration (PAPER.md A3): per interior edge, the two wings turn
 * toward a flat hinge. Loops over packed arrays; no allocation.
 */
final class HingeFlattener {
    /** Folds up to 45° use the plane projection; sharper ones the exact turn (the projection would shorten the wings). */
    private static final float GENTLE_FOLD_COS = 0.7071f;

    private HingeFlattener() {
    }

    /**
     * Hinge flattening per interior edge a-b with wings c and d: each wing moves half way toward the plane
     * of the other wing's triangle (for a gentle fold, up to 45°, that is a turn about the hinge toward a
     * 180° dihedral angle, to first order, and needs no square root); a sharper fold takes the exact turn
     * ({@link #unfold}): the projection would shorten its wings, and past 90° fold them further. The hinge vertices
     * take the opposite of the mean, so the correction neither translates the cloth nor inflates a
     * closed tube, and a sharp crease spreads out into a smooth bend.
     *
     * @param pairs #B*4 (a, b, c, d)
     * @param tris   #B*2 (triangle with c, triangle with d)
     * @param active #V vertices taking part (a hinge with any other is skipped), or null for all
     * @param triN   #F*3 unit triangle normals
     * @param acc   #V*3 accumulator, added to
     * @param g     6 floats of scratch
     */
    static void flatten(int[] pairs, int[] tris, boolean[] active, float[] triN, float[] p, float[] acc, float[] g) {
        flatten(pairs, tris, active, triN, p, 0, pairs.length / 4, acc, null, null, null, g);
    }

    /**
     * {@link #flatten} of hinges e0..e1-1, for one part of a split phase: a hinge with a vertex shared
     * with another part's hinges writes its corrections of c, d, and of a and b (the same) into
     * slots[9e ..] instead (done[e] telling whether it gave any), for the shared vertices to add up in
     * hinge order later ({@link VertexMover#gather}); its other vertices still take theirs into acc.
     *
     * @param slots  #B*9, or null when no vertex is shared
     * @param done   #B, with slots
     * @param shared #V the vertices whose corrections go into slots, or null for none
     */
    static void flatten(int[] pairs, int[] tris, boolean[] active, float[] triN, float[] p, int e0, int e1, float[] acc, float[] slots,
                        boolean[] done, boolean[] shared, float[] g) {
        for (int e = e0; e < e1; e++) {
            if (shared != null) done[e] = false;
            if (active != null && !(active[pairs[4 * e]] && active[pairs[4 * e + 1]] && active[pairs[4 * e + 2]] && active[pairs[4 * e + 3]])) continue;
            int ia = 3 * pairs[4 * e], ib = 3 * pairs[4 * e + 1], ic = 3 * pairs[4 * e + 2], id = 3 * pairs[4 * e + 3];
            int f0 = 3 * tris[2 * e], f1 = 3 * tris[2 * e + 1];
            float n0x = triN[f0], n0y = triN[f0 + 1], n0z = triN[f0 + 2];
            float n1x = triN[f1], n1y = triN[f1 + 1], n1z = triN[f1 + 2];
            float ox = p[ia], oy = p[ia + 1], oz = p[ia + 2];
            float gcx, gcy, gcz, gdx, gdy, gdz;
            if (n0x * n1x + n0y * n1y + n0z * n1z >= GENTLE_FOLD_COS) {
                // c half way to the plane of (a, b, d), d half way to the plane of (a, b, c)
                float sc = -0.5f * ((p[ic] - ox) * n1x + (p[ic + 1] - oy) * n1y + (p[ic + 2] - oz) * n1z);
                float sd = -0.5f * ((p[id] - ox) * n0x + (p[id + 1] - oy) * n0y + (p[id + 2] - oz) * n0z);
                gcx = sc * n1x;
                gcy = sc * n1y;
                gcz = sc * n1z;
                gdx = sd * n0x;
                gdy = sd * n0y;
                gdz = sd * n0z;
            } else {
                if (!unfold(p, ia, ib, ic, id, g)) continue;
                gcx = g[0];
                gcy = g[1];
                gcz = g[2];
                gdx = g[3];
                gdy = g[4];
                gdz = g[5];
            }
            float mx = -0.5f * (gcx + gdx), my = -0.5f * (gcy + gdy), mz = -0.5f * (gcz + gdz);
            if (shared != null && (shared[ia / 3] || shared[ib / 3] || shared[ic / 3] || shared[id / 3])) {
                int o = 9 * e;
                slots[o] = gcx;
                slots[o + 1] = gcy;
                slots[o + 2] = gcz;
                slots[o + 3] = gdx;
                slots[o + 4] = gdy;
                slots[o + 5] = gdz;
                slots[o + 6] = mx;
                slots[o + 7] = my;
                slots[o + 8] = mz;
                done[e] = true;
                // the vertices not shared take theirs as the serial phase would
                if (!shared[ic / 3]) add(acc, ic, gcx, gcy, gcz);
                if (!shared[id / 3]) add(acc, id, gdx, gdy, gdz);
                if (!shared[ia / 3]) add(acc, ia, mx, my, mz);
                if (!shared[ib / 3]) add(acc, ib, mx, my, mz);
                continue;
            }
            acc[ic] += gcx;
            acc[ic + 1] += gcy;
            acc[ic + 2] += gcz;
            acc[id] += gdx;
            acc[id + 1] += gdy;
            acc[id + 2] += gdz;
            acc[ia] += mx;
            acc[ia + 1] += my;
            acc[ia + 2] += mz;
            acc[ib] += mx;
            acc[ib + 1] += my;
            acc[ib + 2] += mz;
        }
    }

    private static void add(float[] acc, int i, float x, float y, float z) {
        acc[i] += x;
        acc[i + 1] += y;
        acc[i + 2] += z;
    }

    /**
     * The exact half turn of both wings about the hinge toward 180°: c goes toward where the plane of a, b,
     * d continues past the hinge, at c's distance from it, and likewise d.
     *
     * @param g receives the corrections of c then d (6 floats)
     * @return false when the hinge or a wing is degenerate (no direction to turn)
     */
    static boolean unfold(float[] p, int ia, int ib, int ic, int id, float[] g) {
        float ox = p[ia], oy = p[ia + 1], oz = p[ia + 2];
        float hx = p[ib] - ox, hy = p[ib + 1] - oy, hz = p[ib + 2] - oz;
        float hl2 = hx * hx + hy * hy + hz * hz;
        if (!(hl2 > 0)) return false;
        float ih = 1 / hl2;
        float cx = p[ic] - ox, cy = p[ic + 1] - oy, cz = p[ic + 2] - oz;
        float dx = p[id] - ox, dy = p[id + 1] - oy, dz = p[id + 2] - oz;
        float cp = (cx * hx + cy * hy + cz * hz) * ih, dp = (dx * hx + dy * hy + dz * hz) * ih;
        // u, v: the wings' offsets from the hinge line
        float ux = cx - cp * hx, uy = cy - cp * hy, uz = cz - cp * hz;
        float vx = dx - dp * hx, vy = dy - dp * hy, vz = dz - dp * hz;
        float uu = ux * ux + uy * uy + uz * uz, vv = vx * vx + vy * vy + vz * vz;
        if (!(uu > 0 && vv > 0)) return false;
        // flat positions: c at |u| along -v, d at |v| along -u
        float k = 1 / (float) Math.sqrt(uu * vv);
        float sc = -uu * k, sd = -vv * k;
        g[0] = 0.5f * (sc * vx - ux);
        g[1] = 0.5f * (sc * vy - uy);
        g[2] = 0.5f * (sc * vz - uz);
        g[3] = 0.5f * (sd * ux - vx);
        g[4] = 0.5f * (sd * uy - vy);
        g[5] = 0.5f * (sd * uz - vz);
        return true;
    }
}
