package dev.kitsuke.wrap;

import java.util.Arrays;

/**
 * The cloth with its seams cut open: every welded vertex that lies on a seam gets one copy per side
 * (per distinct rest point of its corners), so each piece is its own sheet again. Triangles keep
 * their indices. Growth runs on the split cloth so that each piece grows from its own strokes and
 * the seams are closed afterwards by welding and relaxation.
 * <ul>
 * <li>{@code tri}: #F*3, triangles over the copies</li>
 * <li>{@code vertexOf}: #C, the welded vertex of each copy</li>
 * </ul>
 */
final class SeamSplit {
    /** #F*3 triangles over the copies. */
    final int[] tri;
    /** #C welded vertex of each copy. */
    final int[] vertexOf;

    private SeamSplit(int[] tri, int[] vertexOf) {
        this.tri = tri;
        this.vertexOf = vertexOf;
    }

    /**
     * @param tri      #F*3 welded triangles
     * @param cornerUv #F*6 rest coordinates per corner
     * @param triPiece #F piece of each triangle
     * @return the split cloth
     */
    static SeamSplit of(int[] tri, float[] cornerUv, int[] triPiece) {
        int nc = tri.length;
        // corners of one copy share vertex, piece and rest point: sort corners by that key
        Integer[] order = new Integer[nc];
        for (int c = 0; c < nc; c++) order[c] = c;
        Arrays.sort(order, (p, q) -> {
            int d = Integer.compare(tri[p], tri[q]);
            if (d != 0) return d;
            d = Integer.compare(triPiece[p / 3], triPiece[q / 3]);
            if (d != 0) return d;
            d = Float.compare(cornerUv[2 * p], cornerUv[2 * q]);
            if (d != 0) return d;
            d = Float.compare(cornerUv[2 * p + 1], cornerUv[2 * q + 1]);
            return d != 0 ? d : Integer.compare(p, q);
        });
        int[] split = new int[nc];
        int[] vertexOf = new int[nc];
        int copies = 0;
        for (int i = 0; i < nc; i++) {
            int c = order[i];
            boolean same = i > 0 && tri[order[i - 1]] == tri[c] && triPiece[order[i - 1] / 3] == triPiece[c / 3]
                    && cornerUv[2 * order[i - 1]] == cornerUv[2 * c] && cornerUv[2 * order[i - 1] + 1] == cornerUv[2 * c + 1];
            if (!same) vertexOf[copies++] = tri[c];
            split[c] = copies - 1;
        }
        return new SeamSplit(split, Arrays.copyOf(vertexOf, copies));
    }

    /** @return #C */
    int copyCount() {
        return vertexOf.length;
    }
}
