package dev.kitsuke.pattern;

import dev.kitsuke.io.BadInputException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Samples piece outlines for meshing so that both sides of every seam get the same number of points.
 * Each edge is cut at the ends of the seam spans on it; each interval gets {@code ceil(length / s)}
 * segments of equal arc length, a seam interval {@code ceil(max(lengthA, lengthB) / s)} on both sides,
 * so no boundary segment is longer than s.
 */
final class BoundarySampler {
    /** Span ends closer than this (fraction of an edge) are the same point. */
    private static final double SNAP = 1e-9;

    /** Per piece: #B*2 packed boundary points, in outline order, the loop not closed. */
    final double[][] boundary;
    /** Per seam: boundary indices on piece A of the span's points, from the span's start to its end. */
    final int[][] seamA;
    /** Per seam: boundary indices on piece B of the span's points, from the span's start to its end. */
    final int[][] seamB;

    private BoundarySampler(double[][] boundary, int[][] seamA, int[][] seamB) {
        this.boundary = boundary;
        this.seamA = seamA;
        this.seamB = seamB;
    }

    /** One stretch of an edge between two cuts. */
    private static final class Interval {
        final double f0, f1;
        int segments;
        int seam = -1;
        int start;

        Interval(double f0, double f1) {
            this.f0 = f0;
            this.f1 = f1;
        }
    }

    static BoundarySampler sample(Pattern pattern, double s) {
        List<Piece> pieces = pattern.pieces();
        List<Seam> seams = pattern.seams();
        // cuts: 0, 1 and every span end on each edge
        List<List<double[]>> cuts = new ArrayList<>();
        for (Piece p : pieces) {
            List<double[]> perEdge = new ArrayList<>();
            for (int e = 0; e < p.outline().size(); e++) perEdge.add(new double[] {0, 1});
            cuts.add(perEdge);
        }
        for (Seam m : seams) {
            addCuts(cuts.get(m.pieceA()), m.edgeA(), m.a0(), m.a1());
            addCuts(cuts.get(m.pieceB()), m.edgeB(), m.b0(), m.b1());
        }
        // intervals, segment counts
        List<List<Interval[]>> intervals = new ArrayList<>();
        for (int pi = 0; pi < pieces.size(); pi++) {
            Outline o = pieces.get(pi).outline();
            List<Interval[]> perEdge = new ArrayList<>();
            for (int e = 0; e < o.size(); e++) {
                double[] c = uniqueSorted(cuts.get(pi).get(e));
                Interval[] iv = new Interval[c.length - 1];
                double len = o.edge(e).length();
                for (int k = 0; k < iv.length; k++) {
                    iv[k] = new Interval(c[k], c[k + 1]);
                    iv[k].segments = count(len * (c[k + 1] - c[k]), s);
                }
                perEdge.add(iv);
            }
            intervals.add(perEdge);
        }
        Interval[] sideA = new Interval[seams.size()], sideB = new Interval[seams.size()];
        for (int k = 0; k < seams.size(); k++) {
            Seam m = seams.get(k);
            sideA[k] = claim(intervals, pieces, k, m.pieceA(), m.edgeA(), m.a0(), m.a1());
            sideB[k] = claim(intervals, pieces, k, m.pieceB(), m.edgeB(), m.b0(), m.b1());
            int n = count(Math.max(m.lengthA(pattern), m.lengthB(pattern)), s);
            sideA[k].segments = n;
            sideB[k].segments = n;
        }
        // sample each piece's loop
        double[][] boundary = new double[pieces.size()][];
        double[] p = new double[2];
        for (int pi = 0; pi < pieces.size(); pi++) {
            Outline o = pieces.get(pi).outline();
            int total = 0;
            for (Interval[] iv : intervals.get(pi)) for (Interval v : iv) total += v.segments;
            double[] xy = new double[2 * total];
            int b = 0;
            for (int e = 0; e < o.size(); e++) {
                Edge edge = o.edge(e);
                for (Interval v : intervals.get(pi).get(e)) {
                    v.start = b;
                    for (int j = 0; j < v.segments; j++) {
                        edge.point(edge.parameterAt(v.f0 + (v.f1 - v.f0) * j / v.segments), p);
                        xy[2 * b] = p[0];
                        xy[2 * b + 1] = p[1];
                        b++;
                    }
                }
            }
            boundary[pi] = xy;
        }
        int[][] seamA = new int[seams.size()][], seamB = new int[seams.size()][];
        for (int k = 0; k < seams.size(); k++) {
            seamA[k] = spanIndices(sideA[k], boundary[seams.get(k).pieceA()].length / 2);
            seamB[k] = spanIndices(sideB[k], boundary[seams.get(k).pieceB()].length / 2);
        }
        return new BoundarySampler(boundary, seamA, seamB);
    }

    private static int count(double length, double s) {
        return Math.max(1, (int) Math.ceil(length / s - 1e-9));
    }

    private static void addCuts(List<double[]> perEdge, int e, double f0, double f1) {
        double[] c = perEdge.get(e);
        double[] n = Arrays.copyOf(c, c.length + 2);
        n[c.length] = f0;
        n[c.length + 1] = f1;
        perEdge.set(e, n);
    }

    private static double[] uniqueSorted(double[] c) {
        double[] s = c.clone();
        Arrays.sort(s);
        double[] out = new double[s.length];
        int k = 0;
        for (double v : s) if (k == 0 || v - out[k - 1] > SNAP) out[k++] = v;
        out[k - 1] = 1;
        return Arrays.copyOf(out, k);
    }

    private static Interval claim(List<List<Interval[]>> intervals, List<Piece> pieces, int seam, int piece, int edge, double f0, double f1) {
        Interval[] iv = intervals.get(piece).get(edge);
        for (Interval v : iv) {
            if (Math.abs(v.f0 - f0) <= SNAP) {
                String where = "seam " + seam;
                if (Math.abs(v.f1 - f1) > SNAP) {
                    throw new BadInputException(where, "overlaps another seam on edge " + edge + " of piece '" + pieces.get(piece).name() + "'");
                }
                if (v.seam >= 0) {
                    throw new BadInputException(where, "sews the same stretch of edge " + edge + " of piece '"
                            + pieces.get(piece).name() + "' as seam " + v.seam);
                }
                v.seam = seam;
                return v;
            }
        }
        throw new IllegalStateException("span start " + f0 + " is not a cut");
    }

    private static int[] spanIndices(Interval v, int total) {
        int[] idx = new int[v.segments + 1];
        for (int j = 0; j <= v.segments; j++) idx[j] = (v.start + j) % total;
        return idx;
    }
}
