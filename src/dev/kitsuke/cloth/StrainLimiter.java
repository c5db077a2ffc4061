package dev.kitsuke.cloth;

/**
 * The strain-limit phase of a {@link Relaxer} iteration (Provot 1995): edges stretched or squeezed past
 * a bound go back to it. No allocation.
 */
final class StrainLimiter {
    /** Fraction of the bound by which an edge may lie beyond it and still count as at it (float rounding). */
    static final float ROUNDING = 1e-4f;

    private StrainLimiter() {
    }

    /**
     * Brings every edge whose length is off its rest length by more than the factor {@code limit} (above
     * 1 + limit or below 1 - limit times rest) back to that bound, moving both ends equally (only the free
     * one when the other is pinned), in edge order (Gauss-Seidel).
     *
     * @param active #V vertices taking part (an edge with any other is skipped), or null for all
     * @param travel #V, or null: each vertex's travel (the summed lengths of its corrections) is added to it
     * @return how many edges with a free end were beyond the bound by more than {@link #ROUNDING} of it (and
     *         were brought back to it); an edge just brought to the bound can read a rounding beyond it
     */
    static int limit(int[] edges, float[] rest, float limit, boolean[] active, float[] p, boolean[] pinned, float[] travel) {
        int ne = rest.length;
        float hi = 1 + limit, lo = Math.max(0, 1 - limit);
        int beyond = 0;
        for (int e = 0; e < ne; e++) {
            int a = edges[2 * e], b = edges[2 * e + 1];
            if (active != null && !(active[a] && active[b])) continue;
            int ia = 3 * a, ib = 3 * b;
            float dx = p[ib] - p[ia], dy = p[ib + 1] - p[ia + 1], dz = p[ib + 2] - p[ia + 2];
            float l2 = dx * dx + dy * dy + dz * dz, max = hi * rest[e], min = lo * rest[e];
            // most edges pass here without a square root; a zero-length edge has no direction to grow in
            if (!(l2 > max * max) && !(l2 < min * min && l2 > 0)) continue;
            boolean pa = pinned[a], pb = pinned[b];
            if (pa && pb) continue;
            float l = (float) Math.sqrt(l2), bound = l2 > max * max ? max : min, excess = l - bound;
            if (Math.abs(excess) > ROUNDING * bound) beyond++;
            float k = excess / l;
            float ka = pa ? 0 : pb ? k : 0.5f * k, kb = pb ? 0 : pa ? k : 0.5f * k;
            if (travel != null) {
                // each free end moves |k| l: |excess| when it is the only free one, half that otherwise
                float move = pa || pb ? Math.abs(excess) : 0.5f * Math.abs(excess);
                travel[a] += move;
                travel[b] += move;
            }
            p[ia] += ka * dx;
            p[ia + 1] += ka * dy;
            p[ia + 2] += ka * dz;
            p[ib] -= kb * dx;
            p[ib + 1] -= kb * dy;
            p[ib + 2] -= kb * dz;
        }
        return beyond;
    }

    /**
     * Marks as taut ({@link RelaxParams#slackGravity}) the lower end of every edge stretched beyond
     * (1 + tolerance) times its rest length: that edge pulls the vertex up toward what holds it, so the
     * cloth carries its weight. An edge at its rest length (give or take rounding), or squeezed, carries
     * nothing, so loose cloth still falls.
     *
     * @param active    #V vertices taking part (an edge with any other is skipped), or null for all
     * @param tolerance strain an edge may have without carrying weight, e.g. half the strain limit
     * @param taut      #V receives whether a vertex hangs from such an edge
     */
    static void markTaut(int[] edges, float[] rest, boolean[] active, float[] p, float tolerance, boolean[] taut) {
        java.util.Arrays.fill(taut, false);
        float k = (1 + tolerance) * (1 + tolerance);
        for (int e = 0; e < rest.length; e++) {
            int a = edges[2 * e], b = edges[2 * e + 1];
            if (active != null && !(active[a] && active[b])) continue;
            int ia = 3 * a, ib = 3 * b;
            float dx = p[ib] - p[ia], dy = p[ib + 1] - p[ia + 1], dz = p[ib + 2] - p[ia + 2];
            if (dx * dx + dy * dy + dz * dz > k * rest[e] * rest[e]) taut[dy > 0 ? a : b] = true;
        }
    }
}
