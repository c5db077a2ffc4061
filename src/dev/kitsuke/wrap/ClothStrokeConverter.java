package dev.kitsuke.wrap;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.Stroke2D;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Turns strokes drawn on a dressed garment into pattern strokes (PAPER.md Fig. 3: the same pairing
 * works on the 3D cloth as on the 2D pattern). Each point of a cloth stroke lies in a cloth triangle
 * at known barycentrics; the same barycentrics over that triangle's rest corners give the point in
 * its piece's frame. A pattern stroke lies on one piece, so a cloth stroke that runs over a seam keeps
 * its longest stretch on one piece.
 */
public final class ClothStrokeConverter {
    private ClothStrokeConverter() {
    }

    /**
     * Converts one cloth stroke.
     *
     * @param triPiece  #F piece of each cloth triangle
     * @param cornerUv  #F*6 rest (u, v) of each triangle's corners, in its piece's frame (metres)
     * @param clothTri  #P the triangle under each stroke point
     * @param clothBary #P*2 the barycentrics (b1, b2) of each point
     * @param order     the number the pattern stroke gets
     * @return the stroke on the pattern
     * @throws BadInputException when no two distinct points of it lie on one piece
     */
    public static Stroke2D toPattern(int[] triPiece, float[] cornerUv, int[] clothTri, float[] clothBary, int order) {
        int n = clothTri.length;
        // the longest run of consecutive points on one piece (first of equals: deterministic)
        int bestFrom = 0, bestLength = 0;
        for (int i = 0; i < n; ) {
            int j = i;
            while (j < n && triPiece[clothTri[j]] == triPiece[clothTri[i]]) j++;
            if (j - i > bestLength) {
                bestFrom = i;
                bestLength = j - i;
            }
            i = j;
        }
        float[] uv = new float[2 * bestLength];
        int m = 0;
        for (int i = bestFrom; i < bestFrom + bestLength; i++) {
            int o = 6 * clothTri[i];
            float b1 = clothBary[2 * i], b2 = clothBary[2 * i + 1], b0 = 1 - b1 - b2;
            float u = b0 * cornerUv[o] + b1 * cornerUv[o + 2] + b2 * cornerUv[o + 4];
            float v = b0 * cornerUv[o + 1] + b1 * cornerUv[o + 3] + b2 * cornerUv[o + 5];
            // two hits in one spot would make a zero-length segment
            if (m > 0 && uv[2 * m - 2] == u && uv[2 * m - 1] == v) continue;
            uv[2 * m] = u;
            uv[2 * m + 1] = v;
            m++;
        }
        if (m < 2) throw new BadInputException("cloth stroke " + order, "it has fewer than two points on one piece: draw it longer, across the cloth");
        return new Stroke2D(triPiece[clothTri[bestFrom]], Arrays.copyOf(uv, 2 * m), order);
    }

    /**
     * The pattern of a dressed garment with its strokes replaced by the cloth strokes, numbered as
     * they are numbered on the cloth, ready to wrap again with the body strokes.
     *
     * @param pattern the pattern the garment was made from
     * @param mesh    its meshed pattern (the garment's triangles)
     * @param strokes the strokes drawn in the 3D view (the body strokes are not used here)
     * @return the pattern with the converted strokes
     * @throws BadInputException when there is no cloth stroke, or one cannot be converted
     */
    public static Pattern toPattern(Pattern pattern, PatternMesh mesh, StrokeSet strokes) {
        return toPattern(pattern, mesh.triPiece(), mesh.cornerUv(), strokes);
    }

    /**
     * The same for a garment whose triangles may be refined.
     *
     * @param pattern the pattern the garment was made from
     * @param garment the dressed garment ({@link WrapResult#triPiece()}, {@link WrapResult#cornerUv()})
     * @param strokes the strokes drawn in the 3D view
     * @return the pattern with the converted strokes
     * @throws BadInputException when there is no cloth stroke, or one cannot be converted
     */
    public static Pattern toPattern(Pattern pattern, WrapResult garment, StrokeSet strokes) {
        return toPattern(pattern, garment.triPiece(), garment.cornerUv(), strokes);
    }

    private static Pattern toPattern(Pattern pattern, int[] triPiece, float[] cornerUv, StrokeSet strokes) {
        List<Stroke2D> out = new ArrayList<>();
        for (SurfaceStroke s : strokes.sorted(Surface.CLOTH)) {
            for (int f : s.clothTri()) {
                if (f < 0 || f >= triPiece.length) throw new BadInputException("cloth stroke " + s.order(), "it lies on another garment: draw it again");
            }
            out.add(toPattern(triPiece, cornerUv, s.clothTri(), s.clothBary(), s.order()));
        }
        if (out.isEmpty()) throw new BadInputException("strokes", "there is no stroke on the cloth to wrap again with");
        return pattern.withStrokes(out);
    }
}
