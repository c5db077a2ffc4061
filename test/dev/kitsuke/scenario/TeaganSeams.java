package dev.kitsuke.scenario;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Seam;
import java.util.ArrayList;
import java.util.List;

/**
 * The seams of the FreeSewing Teagan T-shirt ({@code ../shared/patterns/freesewing-teagan-tshirt.svg},
 * read with its front and back unfolded), which its SVG does not carry: sides, shoulders, sleeve
 * undersides, and each sleeve cap around its armhole (the front's half and the back's), as a user sews
 * them in the editor. Pieces: 0 front, 1 back, 2 sleeve (the wearer's left, its -x half to the front),
 * 3 sleeve mirrored (the right). Front and back edges, counter-clockwise from the centre of the hem: 0 hem,
 * 1 +x side, 2 +x underarm curve, 3 +x armhole, 4 +x shoulder, 5 and 6 neckline, 7 -x shoulder, 8 -x
 * armhole, 9 -x underarm curve, 10 -x side, 11 hem. The front's +x is the wearer's left, the back's the
 * right (each seen from outside).
 */
final class TeaganSeams {
    private TeaganSeams() {
    }

    /**
     * @param p the Teagan pattern as read from its SVG (unfolded)
     * @return the same pieces and strokes with the seams
     */
    static Pattern sew(Pattern p) {
        List<Seam> s = new ArrayList<>();
        s.add(Seam.of(0, 1, 1, 10, true));
        s.add(Seam.of(0, 10, 1, 1, true));
        s.add(Seam.of(0, 4, 1, 7, true));
        s.add(Seam.of(0, 7, 1, 4, true));
        s.add(Seam.of(2, 1, 2, 7, true));
        s.add(Seam.of(3, 0, 3, 6, true));
        // left armhole: front underarm to shoulder, then back shoulder to underarm; the cap from its +x end
        alongPaths(p, new int[][] {{0, 2}, {0, 3}, {1, 8}, {1, 9}}, new int[][] {{2, 2}, {2, 3}, {2, 4}, {2, 5}, {2, 6}}, s);
        // right armhole: back underarm to shoulder, then front shoulder to underarm
        alongPaths(p, new int[][] {{1, 2}, {1, 3}, {0, 8}, {0, 9}}, new int[][] {{3, 1}, {3, 2}, {3, 3}, {3, 4}, {3, 5}}, s);
        return new Pattern(p.pieces(), s, p.strokes());
    }

    /**
     * Sews path a (edges {piece, edge}, end to end) to path b reversed (a's start meets b's end), split
     * where either path's edges end, each point going to the same fraction of the other path's length.
     */
    private static void alongPaths(Pattern p, int[][] a, int[][] b, List<Seam> out) {
        double la = length(p, a), lb = length(p, b), k = lb / la;
        double ai0 = 0;
        for (int[] ea : a) {
            double lai = p.pieces().get(ea[0]).outline().edge(ea[1]).length(), ai1 = ai0 + lai, bj0 = 0;
            for (int[] eb : b) {
                double lbj = p.pieces().get(eb[0]).outline().edge(eb[1]).length(), bj1 = bj0 + lbj;
                // the part of a's edge whose partners lie on b's edge
                double s0 = Math.max(ai0, (lb - bj1) / k), s1 = Math.min(ai1, (lb - bj0) / k);
                if (s1 - s0 > 1e-6) {
                    double u0 = lb - s1 * k, u1 = lb - s0 * k;
                    out.add(new Seam(ea[0], ea[1], unit((s0 - ai0) / lai), unit((s1 - ai0) / lai), eb[0], eb[1], unit((u0 - bj0) / lbj),
                            unit((u1 - bj0) / lbj), true));
                }
                bj0 = bj1;
            }
            ai0 = ai1;
        }
    }

    private static double length(Pattern p, int[][] path) {
        double l = 0;
        for (int[] e : path) l += p.pieces().get(e[0]).outline().edge(e[1]).length();
        return l;
    }

    private static double unit(double t) {
        return Math.max(0, Math.min(1, t));
    }
}
