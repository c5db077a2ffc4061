package dev.kitsuke.wrap;

import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Stroke2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Says when pieces that had no stroke, reached only through seams, dressed far more stretched than the
 * stroked ones: the sign of a garment that went on twisted because too few of its pieces were stroked.
 * The GarmentCode shirt with strokes on its two front torso panels only (2 cm, 100 or 300 iterations):
 * the worst unstroked panels and sleeves at 110-740 % edge strain against 20-45 % on the stroked panels. A garment merely not relaxed enough is
 * strained on its stroked pieces as much (the same shirt with its four torso panels stroked, after 100
 * iterations: 30-80 % everywhere), so the comparison is with the stroked pieces, not with a bar alone.
 * Flipped triangles are no signal of their own: a well-dressed garment has a few on stroked pieces too.
 */
public final class UnstrokedPieceCheck {
    /** Edge strain past which an unstroked piece may be called badly stretched: 2.5 times the quality bar's 10 %. */
    public static final double TWISTED_STRAIN = 0.25;
    /** How many times the stroked pieces' strain an unstroked piece's must reach to be named. */
    public static final double TIMES_STROKED = 2;
    /** Pieces named in the hint before "and n more". */
    private static final int NAMED = 4;

    private UnstrokedPieceCheck() {
    }

    /**
     * @param pattern the pattern the garment was wrapped from, with the strokes of that wrap
     * @param garment the dressed garment
     * @return one line naming the unstroked pieces whose edges are strained past {@link #TWISTED_STRAIN} and
     *         past {@link #TIMES_STROKED} times any stroked piece's (worst first), and what to do; null when
     *         there is none
     */
    public static String hint(Pattern pattern, WrapResult garment) {
        int np = pattern.pieces().size();
        boolean[] stroked = new boolean[np];
        for (Stroke2D s : pattern.strokes()) {
            if (s.piece() >= 0 && s.piece() < np) stroked[s.piece()] = true;
        }
        double[] worst = worstStrain(garment, np, new double[np]);
        double onStroked = 0;
        for (int p = 0; p < np; p++) {
            if (stroked[p]) onStroked = Math.max(onStroked, worst[p]);
        }
        double limit = Math.max(TWISTED_STRAIN, TIMES_STROKED * onStroked);
        List<Integer> bad = new ArrayList<>();
        for (int p = 0; p < np; p++) {
            if (!stroked[p] && worst[p] > limit) bad.add(p);
        }
        if (bad.isEmpty()) return null;
        // worst first, then by index: deterministic
        bad.sort((a, b) -> worst[a] != worst[b] ? Double.compare(worst[b], worst[a]) : Integer.compare(a, b));
        List<String> named = new ArrayList<>();
        for (int i = 0; i < Math.min(NAMED, bad.size()); i++) {
            int p = bad.get(i);
            named.add(String.format(Locale.ROOT, "%.0f %% on '%s'", 100 * worst[p], pattern.pieces().get(p).name()));
        }
        String more = bad.size() > NAMED ? " and " + (bad.size() - NAMED) + " more" : "";
        boolean one = bad.size() == 1;
        return String.format(Locale.ROOT, "%s without a stroke dressed far more stretched than the stroked ones (strain max %s%s; "
                + "%.0f %% at most on the stroked pieces): reached only through seams, %s may have gone on twisted; draw a stroke on %s "
                + "and its partner on the body", one ? "a piece" : bad.size() + " pieces", String.join(", ", named), more, 100 * onStroked,
                one ? "it" : "they", one ? "it" : "each");
    }

    /**
     * Largest edge strain |l/l0 - 1| of each piece's edges (a seam edge counts for both its pieces).
     *
     * @param garment the garment
     * @param pieces  the number of pieces
     * @param dest    #pieces, receives the strains
     * @return dest
     */
    static double[] worstStrain(WrapResult garment, int pieces, double[] dest) {
        ClothModel m = garment.model();
        float[] pos = garment.state().pos;
        int[] triPiece = garment.triPiece();
        for (int e = 0; e < m.edgeCount(); e++) {
            int a = 3 * m.edges[2 * e], b = 3 * m.edges[2 * e + 1];
            double dx = pos[a] - pos[b], dy = pos[a + 1] - pos[b + 1], dz = pos[a + 2] - pos[b + 2];
            double s = Math.abs(Math.sqrt(dx * dx + dy * dy + dz * dz) / m.restLength[e] - 1);
            // a coordinate that is not a number is the quality figures' to report, not a stretch
            if (!Double.isFinite(s)) continue;
            for (int k = 0; k < 2; k++) {
                int f = m.edgeTris[2 * e + k];
                if (f < 0) continue;
                int p = triPiece[f];
                if (p >= 0 && p < pieces) dest[p] = Math.max(dest[p], s);
            }
        }
        return dest;
    }
}
