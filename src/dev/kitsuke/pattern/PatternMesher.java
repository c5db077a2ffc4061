package dev.kitsuke.pattern;

import dev.kitsuke.io.BadInputException;
import java.util.Arrays;
import java.util.List;
import org.locationtech.jts.geom.GeometryFactory;

/**
 * Meshes a pattern into one welded cloth mesh at a target edge length s.
 * <p>
 * Each piece: its outline sampled so that both sides of each seam get the same number of points
 * (segments no longer than s), a triangular lattice of Steiner points at spacing s inset by 0.5 s, JTS
 * Delaunay, the triangles inside kept. Seam points are then welded pairwise (span start to span start,
 * or to span end when the seam is reversed) into shared vertices. Deterministic: the same pattern and s
 * give identical arrays.
 */
public final class PatternMesher {
    /** The default target edge length, metres (1 cm). */
    public static final double DEFAULT_EDGE_LENGTH = 0.01;
    /** Smallest edge length accepted, metres. */
    public static final double MIN_EDGE_LENGTH = 1e-4;

    private PatternMesher() {
    }

    /**
     * @param pattern    the pattern (its outlines must be valid)
     * @param edgeLength target edge length s, metres
     * @return the welded mesh
     * @throws BadInputException when s is out of range, an outline is invalid, or seams overlap
     */
    public static PatternMesh mesh(Pattern pattern, double edgeLength) {
        if (!(edgeLength >= MIN_EDGE_LENGTH) || !Double.isFinite(edgeLength)) {
            throw new BadInputException("edge length", "must be a number >= " + MIN_EDGE_LENGTH + " m, got " + edgeLength);
        }
        List<Piece> pieces = pattern.pieces();
        for (Piece p : pieces) OutlineValidator.require(p.outline(), "piece '" + p.name() + "'");
        double s = edgeLength;
        // sample outlines with matched seam counts, triangulate each piece
        BoundarySampler bs = BoundarySampler.sample(pattern, s);
        GeometryFactory gf = new GeometryFactory();
        PieceTriangulator[] pt = new PieceTriangulator[pieces.size()];
        int[] offset = new int[pieces.size() + 1];
        for (int i = 0; i < pieces.size(); i++) {
            pt[i] = PieceTriangulator.triangulate(bs.boundary[i], s, pieces.get(i).flipped(), gf);
            offset[i + 1] = offset[i] + pt[i].xy.length / 2;
        }
        // weld seam points: union-find whose root is the smallest index, so the first piece wins
        int total = offset[pieces.size()];
        int[] parent = new int[total];
        for (int i = 0; i < total; i++) parent[i] = i;
        List<Seam> seams = pattern.seams();
        for (int k = 0; k < seams.size(); k++) {
            Seam m = seams.get(k);
            int[] a = bs.seamA[k], b = bs.seamB[k];
            int n = a.length - 1;
            for (int j = 0; j <= n; j++) {
                union(parent, offset[m.pieceA()] + a[j], offset[m.pieceB()] + b[m.reversed() ? n - j : j]);
            }
        }
        // number the welded vertices in order of their smallest member
        int[] id = new int[total];
        int nv = 0;
        for (int i = 0; i < total; i++) id[i] = find(parent, i) == i ? nv++ : -1;
        for (int i = 0; i < total; i++) if (id[i] < 0) id[i] = id[find(parent, i)];
        float[] vertexUv = new float[2 * nv], layout = new float[3 * nv];
        int[] vertexPiece = new int[nv];
        double[] lp = new double[2];
        for (int pi = 0; pi < pieces.size(); pi++) {
            double[] xy = pt[pi].xy;
            for (int i = 0; i < xy.length / 2; i++) {
                int g = offset[pi] + i;
                if (find(parent, g) != g) continue;
                int v = id[g];
                vertexUv[2 * v] = (float) xy[2 * i];
                vertexUv[2 * v + 1] = (float) xy[2 * i + 1];
                vertexPiece[v] = pi;
                pieces.get(pi).toLayout(xy[2 * i], xy[2 * i + 1], lp);
                layout[3 * v] = (float) lp[0];
                layout[3 * v + 1] = (float) lp[1];
            }
        }
        // triangles grouped by piece, corners with their own piece's rest point; drop any a weld collapsed
        int nf = 0;
        for (PieceTriangulator t : pt) nf += t.tri.length / 3;
        int[] tri = new int[3 * nf];
        float[] cornerUv = new float[6 * nf];
        int[] triPiece = new int[nf];
        int[] start = new int[pieces.size() + 1];
        int f = 0;
        for (int pi = 0; pi < pieces.size(); pi++) {
            start[pi] = f;
            int[] lt = pt[pi].tri;
            double[] xy = pt[pi].xy;
            for (int t = 0; t < lt.length; t += 3) {
                int v0 = id[offset[pi] + lt[t]], v1 = id[offset[pi] + lt[t + 1]], v2 = id[offset[pi] + lt[t + 2]];
                if (v0 == v1 || v1 == v2 || v0 == v2) continue;
                tri[3 * f] = v0;
                tri[3 * f + 1] = v1;
                tri[3 * f + 2] = v2;
                for (int k = 0; k < 3; k++) {
                    cornerUv[6 * f + 2 * k] = (float) xy[2 * lt[t + k]];
                    cornerUv[6 * f + 2 * k + 1] = (float) xy[2 * lt[t + k] + 1];
                }
                triPiece[f] = pi;
                f++;
            }
        }
        start[pieces.size()] = f;
        return new PatternMesh(Arrays.copyOf(tri, 3 * f), Arrays.copyOf(cornerUv, 6 * f), Arrays.copyOf(triPiece, f),
                vertexUv, vertexPiece, layout, start, s);
    }

    /**
     * Meshes one piece alone (no seams).
     *
     * @param piece      the piece
     * @param edgeLength target edge length s, metres
     * @return its mesh
     */
    public static PatternMesh mesh(Piece piece, double edgeLength) {
        return mesh(new Pattern(List.of(piece)), edgeLength);
    }

    private static int find(int[] parent, int i) {
        while (parent[i] != i) {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        return i;
    }

    private static void union(int[] parent, int a, int b) {
        int ra = find(parent, a), rb = find(parent, b);
        if (ra < rb) parent[rb] = ra;
        else if (rb < ra) parent[ra] = rb;
    }
}
