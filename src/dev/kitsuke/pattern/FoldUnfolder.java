package dev.kitsuke.pattern;

import java.util.ArrayList;
import java.util.List;

/**
 * Unfolds a piece cut on the fold into the whole piece: the straight edges lying on the fold line
 * x = 0 are removed and the rest of the outline is joined to its mirror image about that line.
 */
public final class FoldUnfolder {
    private static final double[] MIRROR_X = {-1, 0, 0, 0, 1, 0};

    private FoldUnfolder() {
    }

    /**
     * @param half      the half outline, one run of straight edges on x = 0, the rest on one side of it
     * @param tolerance how far from x = 0 a fold edge's ends may lie, in the outline's units
     * @return the whole outline: the half's other edges, in order, then their mirror images back to the start;
     *         its loop runs the same way as the half's
     * @throws IllegalArgumentException when the outline has no edge on x = 0, several separate runs of them,
     *         or edges on both sides of the fold
     */
    public static Outline unfold(Outline half, double tolerance) {
        int n = half.size();
        boolean[] fold = new boolean[n];
        int count = 0;
        for (int i = 0; i < n; i++) {
            Edge e = half.edge(i);
            fold[i] = !e.isCubic() && Math.abs(e.x0()) <= tolerance && Math.abs(e.x1()) <= tolerance;
            if (fold[i]) count++;
        }
        if (count == 0) throw new IllegalArgumentException("no straight edge lies on the fold line x = 0");
        if (count == n) throw new IllegalArgumentException("every edge lies on the fold line x = 0");
        // the first edge after the run of fold edges
        int first = -1, runs = 0;
        for (int i = 0; i < n; i++) {
            if (!fold[i] && fold[(i + n - 1) % n]) {
                first = i;
                runs++;
            }
        }
        if (runs != 1) throw new IllegalArgumentException("the outline meets the fold line x = 0 in " + runs + " separate runs");
        List<Edge> h = new ArrayList<>(n - count);
        double side = 0;
        for (int k = 0; k < n - count; k++) {
            Edge e = half.edge((first + k) % n);
            side += e.x0() + e.x1() + e.c1x() + e.c2x();
            h.add(e);
        }
        // snap the two ends onto the fold
        Edge a = h.get(0);
        h.set(0, a.withEnds(0, a.y0(), a.x1(), a.y1()));
        Edge b = h.get(h.size() - 1);
        h.set(h.size() - 1, b.withEnds(b.x0(), b.y0(), 0, b.y1()));
        if (h.size() == 1) h.set(0, a.withEnds(0, a.y0(), 0, a.y1()));
        double sign = Math.signum(side);
        for (Edge e : h) {
            double[] xs = {e.x0(), e.c1x(), e.c2x(), e.x1()};
            for (double x : xs) {
                if (x * sign < -tolerance) {
                    throw new IllegalArgumentException("the outline lies on both sides of the fold line x = 0");
                }
            }
        }
        List<Edge> whole = new ArrayList<>(2 * h.size());
        whole.addAll(h);
        for (int k = h.size() - 1; k >= 0; k--) whole.add(h.get(k).transformed(MIRROR_X).reversed());
        return new Outline(whole);
    }
}
