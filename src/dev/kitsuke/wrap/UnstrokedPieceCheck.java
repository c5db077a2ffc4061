package dev.kitsuke.wrap;

import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Stroke2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Says when a garment with pieces that had no stroke, reached only through seams, dressed badly
 * stretched, and names those pieces: the sign of a garment that went on twisted because too few of its
 * pieces were stroked. Measured (2 cm cloth): the GarmentCode shirt with strokes on two of its four torso
 * panels, 250-740 % edge strain; the default T-shirt wrapped again with strokes down its centre front and
 * back only, 280-700 %; the shirt with its four torso panels stroked but not its sleeves, 81 % after 100
 * iterations. With every piece stroked the same wraps stay at 8-13 %, and the torso-only shirt is at
 * 8-9 % after 200-300 iterations (no hint then). Flipped triangles are no
 * signal of their own: a well-dressed garment has a few on stroked pieces too.
 */
public final class UnstrokedPieceCheck {
    /** Edge strain past which the garment is called badly stretched: 2.5 times the quality bar's 10 %. */
    public static final double TWISTED_STRAIN = 0.25;
    /** Pieces named in the hint before "and n more". */
    private static final int NAMED = 4;

    private UnstrokedPieceCheck() {
    }

    /**
     * @param pattern the pattern the garment was wrapped from, with the strokes of that wrap
     * @param garment the dressed garment
     * @return one line, when some edge is strained past {@link #TWISTED_STRAIN} and some piece had no
     *         stroke, naming those pieces (the most strained first, with their strain) and what to do;
     *         null otherwise
     */
    public static String hint(Pattern pattern, WrapResult garment) {
        int np = pattern.pieces().size();
        boolean[] stroked = new boolean[np];
        for (Stroke2D s : pattern.strokes()) {
            if (s.piece() >= 0 && s.piece() < np) stroked[s.piece()] = true;
        }
        double[] worst = worstStrain(garment, np, new double[np]);
        double max = 0;
        List<Integer> bare = new ArrayList<>();
        for (int p = 0; p < np; p++) {
            max = Math.max(max, worst[p]);
            if (!stroked[p]) bare.add(p);
        }
        if (bare.isEmpty() || !(max > TWISTED_STRAIN)) return null;
        // the most strained first, then by index: deterministic
        bare.sort((a, b) -> worst[a] != worst[b] ? Double.compare(worst[b], worst[a]) : Integer.compare(a, b));
        List<String> named = new ArrayList<>();
        for (int i = 0; i < Math.min(NAMED, bare.size()); i++) {
            int p = bare.get(i);
            named.add(String.format(Locale.ROOT, "'%s' (%.0f %%)", pattern.pieces().get(p).name(), 100 * worst[p]));
        }
        String more = bare.size() > NAMED ? " and " + (bare.size() - NAMED) + " more" : "";
        boolean one = bare.size() == 1;
        return String.format(Locale.ROOT, "strain up to %.0f %% with %s reached only through seams, without a stroke: %s%s; "
                + "a garment so stretched may have gone on twisted: draw a stroke on %s and its partner on the body", 100 * max,
                one ? "a piece" : bare.size() + " pieces", String.join(", ", named), more, one ? "it" : "each");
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
