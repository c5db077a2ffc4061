package dev.kitsuke.export;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.Piece;
import java.util.ArrayList;
import java.util.List;

/**
 * A garment as it is exported: where its vertices are and where each triangle corner lies on the cut
 * cloth. The arrays are shared, not copied: treat them as read-only.
 *
 * @param pos        #V*3 packed xyz, metres
 * @param tri        #F*3 vertex indices, counter-clockwise seen from the cloth's front side
 * @param cornerUv   #F*6 rest (u, v) of each triangle corner in its piece's frame, metres (a vertex on a
 *                   seam has one in each of its pieces)
 * @param triPiece   #F piece index of each triangle; triangles of a piece are contiguous
 * @param pieceNames the pieces' names, by index
 */
public record GarmentSurface(float[] pos, int[] tri, float[] cornerUv, int[] triPiece, List<String> pieceNames) {
    /**
     * @throws IllegalArgumentException when the shapes do not agree or an index is out of range
     */
    public GarmentSurface {
        int nf = tri.length / 3, nv = pos.length / 3;
        if (pos.length % 3 != 0 || tri.length % 3 != 0) throw new IllegalArgumentException("pos and tri lengths must be multiples of 3");
        if (cornerUv.length != 6 * nf) throw new IllegalArgumentException("cornerUv needs 6 floats per triangle, has " + cornerUv.length + " for " + nf);
        if (triPiece.length != nf) throw new IllegalArgumentException("triPiece needs one piece per triangle");
        for (int v : tri) if (v < 0 || v >= nv) throw new IllegalArgumentException("vertex index " + v + " out of range 0.." + (nv - 1));
        for (int p : triPiece) if (p < 0 || p >= pieceNames.size()) throw new IllegalArgumentException("piece index " + p + " out of range");
        pieceNames = List.copyOf(pieceNames);
    }

    /**
     * The garment a pattern was meshed and wrapped into.
     *
     * @param mesh     the meshed pattern (rest coordinates, pieces)
     * @param clothTri #F*3 the cloth's triangles (corner k of triangle f has rest point k of triangle f in mesh)
     * @param pos      #V*3 the cloth's positions now, metres
     * @param pattern  the pattern it was meshed from (piece names)
     * @return the garment
     * @throws BadInputException when a position is not finite (nothing should be written then), or the cloth
     *                           was refined (its triangles are no longer the meshed pattern's)
     */
    public static GarmentSurface of(PatternMesh mesh, int[] clothTri, float[] pos, Pattern pattern) {
        int bad = 0;
        for (float f : pos) if (!Float.isFinite(f)) bad++;
        if (bad > 0) throw new BadInputException("garment", "positions are not finite; nothing exported");
        if (clothTri.length != mesh.tri().length) {
            throw new BadInputException("garment", "the cloth was refined (" + clothTri.length / 3 + " triangles from the pattern's "
                    + mesh.triangleCount() + "); refined cloth cannot be exported yet");
        }
        List<String> names = new ArrayList<>();
        for (Piece p : pattern.pieces()) names.add(p.name());
        return new GarmentSurface(pos, clothTri, mesh.cornerUv(), mesh.triPiece(), names);
    }

    /** @return #V */
    public int vertexCount() {
        return pos.length / 3;
    }

    /** @return #F */
    public int triangleCount() {
        return tri.length / 3;
    }
}
