package dev.kitsuke.pattern;

import dev.kitsuke.mesh.TriMesh;

/**
 * A pattern meshed into one welded cloth mesh: the two sides of every seam share their vertices.
 * Immutable; the arrays are shared, not copied: treat them as read-only.
 * <ul>
 * <li>{@code tri}: #F*3 vertex indices, counter-clockwise seen from the front side of the triangle's piece</li>
 * <li>{@code cornerUv}: #F*6 rest (u, v) in metres of each triangle corner in its own piece's frame
 *     (a welded seam vertex has a different rest point in each piece, hence per corner)</li>
 * <li>{@code triPiece}: #F piece index; triangles come grouped by piece, in piece order</li>
 * <li>{@code vertexUv}: #V*2 rest coordinates in the frame of {@code vertexPiece}</li>
 * <li>{@code vertexPiece}: #V the first piece a vertex belongs to</li>
 * <li>{@code layoutPos}: #V*3 the pattern laid out flat as in the editor (z = 0), metres</li>
 * </ul>
 */
public final class PatternMesh {
    private final int[] tri;
    private final float[] cornerUv;
    private final int[] triPiece;
    private final float[] vertexUv;
    private final int[] vertexPiece;
    private final float[] layoutPos;
    private final int[] pieceTriStart;
    private final double edgeLength;

    PatternMesh(int[] tri, float[] cornerUv, int[] triPiece, float[] vertexUv, int[] vertexPiece, float[] layoutPos,
                int[] pieceTriStart, double edgeLength) {
        this.tri = tri;
        this.cornerUv = cornerUv;
        this.triPiece = triPiece;
        this.vertexUv = vertexUv;
        this.vertexPiece = vertexPiece;
        this.layoutPos = layoutPos;
        this.pieceTriStart = pieceTriStart;
        this.edgeLength = edgeLength;
    }

    /**
     * A meshed pattern from its arrays, as a project file stores them (not copied).
     *
     * @param tri         #F*3 vertex indices
     * @param cornerUv    #F*6 rest (u, v) per corner, metres
     * @param triPiece    #F piece index, grouped by piece in piece order
     * @param vertexUv    #V*2 rest coordinates
     * @param vertexPiece #V the first piece of each vertex
     * @param layoutPos   #V*3 layout positions
     * @param pieceCount  the number of pieces
     * @param edgeLength  the target edge length it was made with, metres
     * @return the mesh
     * @throws IllegalArgumentException when the shapes disagree, an index is out of range or the
     *                                  triangles are not grouped by piece
     */
    public static PatternMesh of(int[] tri, float[] cornerUv, int[] triPiece, float[] vertexUv, int[] vertexPiece, float[] layoutPos,
                                 int pieceCount, double edgeLength) {
        int nf = triPiece.length, nv = vertexPiece.length;
        if (tri.length != 3 * nf || cornerUv.length != 6 * nf) throw new IllegalArgumentException("tri and cornerUv must hold 3 and 6 values per triangle");
        if (vertexUv.length != 2 * nv || layoutPos.length != 3 * nv) throw new IllegalArgumentException("vertexUv and layoutPos must hold 2 and 3 values per vertex");
        for (int v : tri) if (v < 0 || v >= nv) throw new IllegalArgumentException("vertex index " + v + " out of range 0.." + (nv - 1));
        for (int p : vertexPiece) if (p < 0 || p >= pieceCount) throw new IllegalArgumentException("vertex piece " + p + " out of range");
        int[] start = new int[pieceCount + 1];
        for (int f = 0; f < nf; f++) {
            int p = triPiece[f];
            if (p < 0 || p >= pieceCount) throw new IllegalArgumentException("triangle piece " + p + " out of range");
            if (f > 0 && p < triPiece[f - 1]) throw new IllegalArgumentException("triangles are not grouped by piece at triangle " + f);
            start[p + 1]++;
        }
        for (int i = 0; i < pieceCount; i++) start[i + 1] += start[i];
        if (!(edgeLength > 0)) throw new IllegalArgumentException("edge length must be positive");
        return new PatternMesh(tri, cornerUv, triPiece, vertexUv, vertexPiece, layoutPos, start, edgeLength);
    }

    /** @return #V, welded vertices */
    public int vertexCount() { return vertexPiece.length; }
    /** @return #F */
    public int triangleCount() { return triPiece.length; }
    /** @return #F*3 vertex indices, counter-clockwise seen from the front of the triangle's piece */
    public int[] tri() { return tri; }
    /** @return #F*6 rest (u, v) of each triangle corner, metres, in its piece's frame */
    public float[] cornerUv() { return cornerUv; }
    /** @return #F piece index of each triangle */
    public int[] triPiece() { return triPiece; }
    /** @return #V*2 rest coordinates in the frame of {@link #vertexPiece()} */
    public float[] vertexUv() { return vertexUv; }
    /** @return #V the first piece each vertex belongs to */
    public int[] vertexPiece() { return vertexPiece; }
    /** @return #V*3 layout positions (z = 0), metres */
    public float[] layoutPos() { return layoutPos; }
    /** @return the target edge length the mesh was made with, metres */
    public double edgeLength() { return edgeLength; }

    /** @return the number of pieces */
    public int pieceCount() { return pieceTriStart.length - 1; }

    /**
     * Triangles of piece i are {@code [pieceTriangleStart(i), pieceTriangleStart(i + 1))}.
     *
     * @param i piece index, 0..pieceCount()
     * @return the first triangle of piece i (the triangle count for i = pieceCount())
     */
    public int pieceTriangleStart(int i) { return pieceTriStart[i]; }

    /**
     * @param f triangle index
     * @return the rest area of triangle f, square metres, positive when it is counter-clockwise in its
     *         piece frame (unflipped pieces), negative for flipped pieces
     */
    public double restSignedArea(int f) {
        int o = 6 * f;
        double ax = cornerUv[o], ay = cornerUv[o + 1];
        return 0.5 * ((cornerUv[o + 2] - ax) * (cornerUv[o + 5] - ay) - (cornerUv[o + 4] - ax) * (cornerUv[o + 3] - ay));
    }

    /**
     * @param piece a piece index, or -1 for all
     * @return the summed rest area of the piece's triangles, square metres
     */
    public double restArea(int piece) {
        int f0 = piece < 0 ? 0 : pieceTriStart[piece], f1 = piece < 0 ? triangleCount() : pieceTriStart[piece + 1];
        double a = 0;
        for (int f = f0; f < f1; f++) a += Math.abs(restSignedArea(f));
        return a;
    }

    /**
     * @param piece a piece index, or -1 for all
     * @return the smallest interior angle of the piece's rest triangles, degrees (180 when it has none)
     */
    public double minAngleDegrees(int piece) {
        int f0 = piece < 0 ? 0 : pieceTriStart[piece], f1 = piece < 0 ? triangleCount() : pieceTriStart[piece + 1];
        double min = Math.PI;
        for (int f = f0; f < f1; f++) {
            int o = 6 * f;
            for (int k = 0; k < 3; k++) {
                int a = o + 2 * k, b = o + 2 * ((k + 1) % 3), c = o + 2 * ((k + 2) % 3);
                double ux = cornerUv[b] - cornerUv[a], uy = cornerUv[b + 1] - cornerUv[a + 1];
                double vx = cornerUv[c] - cornerUv[a], vy = cornerUv[c + 1] - cornerUv[a + 1];
                double ang = Math.atan2(Math.abs(ux * vy - uy * vx), ux * vx + uy * vy);
                min = Math.min(min, ang);
            }
        }
        return Math.toDegrees(min);
    }

    /**
     * @param piece a piece index
     * @return how many distinct vertices the piece's triangles use
     */
    public int pieceVertexCount(int piece) {
        boolean[] seen = new boolean[vertexCount()];
        int n = 0;
        for (int f = pieceTriStart[piece]; f < pieceTriStart[piece + 1]; f++) {
            for (int k = 0; k < 3; k++) {
                int v = tri[3 * f + k];
                if (!seen[v]) {
                    seen[v] = true;
                    n++;
                }
            }
        }
        return n;
    }

    /** @return the flat layout as a triangle mesh (pos = layoutPos, uv = vertexUv) */
    public TriMesh toLayoutMesh() {
        return new TriMesh(layoutPos, tri, vertexUv);
    }
}
