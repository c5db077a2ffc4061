package dev.kitsuke.export;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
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
     * The garment a pattern was meshed and wrapped into, refined or not; its triangles go piece by piece
     * (a refined cloth has its new triangles after the mesh's), each piece's in the order they had.
     *
     * @param clothTri #F*3 the cloth's triangles
     * @param pos      #V*3 the cloth's positions now, metres
     * @param triPiece #F the piece of each triangle, or null when it is not known (a refined cloth of an old project)
     * @param cornerUv #F*6 the rest (u, v) of each triangle corner in its piece's frame, or null with triPiece
     * @param pattern  the pattern it was meshed from (piece names)
     * @return the garment
     * @throws BadInputException when a position is not finite (nothing should be written then), or the
     *                           triangles' pieces are not known
     */
    public static GarmentSurface of(int[] clothTri, float[] pos, int[] triPiece, float[] cornerUv, Pattern pattern) {
        int bad = 0;
        for (float f : pos) if (!Float.isFinite(f)) bad++;
        if (bad > 0) throw new BadInputException("garment", "positions are not finite; nothing exported");
        int nf = clothTri.length / 3;
        if (triPiece == null || triPiece.length != nf || cornerUv == null || cornerUv.length != 6 * nf) {
            throw new BadInputException("garment", "the cloth was refined in a project that did not keep its triangles' pieces; wrap it again to export it");
        }
        List<String> names = new ArrayList<>();
        for (Piece p : pattern.pieces()) names.add(p.name());
        for (int p : triPiece) {
            if (p < 0 || p >= names.size()) throw new BadInputException("garment", "a triangle lies on piece " + p + ", which the pattern has not");
        }
        // piece by piece, stably: a counting sort by piece
        int[] start = new int[names.size() + 1];
        for (int p : triPiece) start[p + 1]++;
        for (int p = 0; p < names.size(); p++) start[p + 1] += start[p];
        int[] tri = new int[clothTri.length], piece = new int[nf];
        float[] uv = new float[cornerUv.length];
        for (int f = 0; f < nf; f++) {
            int to = start[triPiece[f]]++;
            System.arraycopy(clothTri, 3 * f, tri, 3 * to, 3);
            System.arraycopy(cornerUv, 6 * f, uv, 6 * to, 6);
            piece[to] = triPiece[f];
        }
        return new GarmentSurface(pos, tri, uv, piece, names);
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
