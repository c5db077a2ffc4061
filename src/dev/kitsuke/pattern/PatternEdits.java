package dev.kitsuke.pattern;

import java.util.ArrayList;
import java.util.List;
import java.util.function.UnaryOperator;

/**
 * Edits of a pattern that change a piece's outline and keep the seams and strokes that refer to it
 * consistent: inserting and removing outline points (seam spans follow the edges they lie on, and a
 * seam split by a new point becomes two seams that still match point for point), mirroring, scaling,
 * rotating and duplicating pieces. Every method returns a new pattern; none checks outline validity
 * (see {@link OutlineValidator}).
 */
public final class PatternEdits {
    private PatternEdits() {
    }

    /** One side of a seam: edge index and span. */
    private record Side(int edge, double s0, double s1) {
    }

    /** Maps one seam side on the edited piece; returns null when the side must be split at {@code splitAt}. */
    private interface SideMap {
        Side map(Side s);
    }

    /**
     * Inserts an outline point on edge {@code edge} of piece {@code piece} at curve parameter t. Seams on
     * later edges move one index up; a seam on the split edge moves to the part it lies on, and a seam
     * that spans the new point is split into two seams, their other sides divided in the same proportion.
     *
     * @param p     the pattern
     * @param piece piece index
     * @param edge  edge index
     * @param t     curve parameter in (0, 1)
     * @return the new pattern
     */
    public static Pattern insertVertex(Pattern p, int piece, int edge, double t) {
        Piece pc = p.pieces().get(piece);
        Edge[] parts = pc.outline().edge(edge).split(t);
        double l0 = parts[0].length(), l1 = parts[1].length();
        double f = l0 / (l0 + l1);
        Piece np = pc.withOutline(pc.outline().withVertexInserted(edge, t));
        List<Seam> seams = new ArrayList<>();
        for (Seam s : p.seams()) {
            mapSeam(s, piece, side -> {
                if (side.edge() < edge) return side;
                if (side.edge() > edge) return new Side(side.edge() + 1, side.s0(), side.s1());
                if (side.s1() <= f) return new Side(edge, side.s0() / f, Math.min(1, side.s1() / f));
                if (side.s0() >= f) return new Side(edge + 1, Math.max(0, (side.s0() - f) / (1 - f)), (side.s1() - f) / (1 - f));
                return null;
            }, f, seams);
        }
        return new Pattern(replaced(p.pieces(), piece, np), seams, p.strokes());
    }

    /**
     * Removes outline point {@code vertex} of piece {@code piece}, merging the edges before and after it
     * (see {@link Outline#withVertexRemoved(int)}). Seams on the two merged edges keep their place on
     * the merged edge in proportion to the old edge lengths; seams on later edges move one index down.
     *
     * @param p      the pattern
     * @param piece  piece index
     * @param vertex vertex index
     * @return the new pattern
     * @throws IllegalArgumentException when the piece has only two edges
     */
    public static Pattern removeVertex(Pattern p, int piece, int vertex) {
        Piece pc = p.pieces().get(piece);
        Outline o = pc.outline();
        int n = o.size();
        int prev = (vertex + n - 1) % n;
        double lp = o.edge(prev).length(), li = o.edge(vertex).length();
        double w = lp + li > 0 ? lp / (lp + li) : 0.5;
        int merged = prev > vertex ? prev - 1 : prev;
        Piece np = pc.withOutline(o.withVertexRemoved(vertex));
        List<Seam> seams = new ArrayList<>();
        for (Seam s : p.seams()) {
            mapSeam(s, piece, side -> {
                if (side.edge() == prev) return new Side(merged, w * side.s0(), w * side.s1());
                if (side.edge() == vertex) return new Side(merged, w + (1 - w) * side.s0(), Math.min(1, w + (1 - w) * side.s1()));
                return new Side(side.edge() > vertex ? side.edge() - 1 : side.edge(), side.s0(), side.s1());
            }, 0, seams);
        }
        return new Pattern(replaced(p.pieces(), piece, np), seams, p.strokes());
    }

    /**
     * Mirrors a piece as it appears in the layout, across the vertical (or horizontal) line through the
     * centre of its bounding box. The outline is then run backwards so it keeps its direction (edge
     * {@code i} becomes edge {@code n - 1 - i}); seams follow their edges, and the piece's strokes,
     * fold and grain lines are mirrored with it.
     *
     * @param p          the pattern
     * @param piece      piece index
     * @param horizontal true to mirror left-right, false top-bottom
     * @return the new pattern
     */
    public static Pattern mirror(Pattern p, int piece, boolean horizontal) {
        Piece pc = p.pieces().get(piece);
        Outline o = pc.outline();
        int n = o.size();
        double[] box = bounds(o);
        double cx = 0.5 * (box[0] + box[2]), cy = 0.5 * (box[1] + box[3]);
        // With F = diag(-1, 1): F R(theta) = R(-theta) F, and diag(1, -1) R(theta) = R(pi - theta) F, so a
        // layout mirror is a local mirror across x = cx followed by a new rotation.
        double[] c = pc.toLayout(cx, cy, new double[2]);
        double rot = (horizontal ? 0 : Math.PI) - pc.rotation();
        double[] m = {-1, 0, 2 * cx, 0, 1, 0};
        Outline mo = o.transformed(m).reversed();
        Piece np = new Piece(pc.name(), mo, 0, 0, rot, pc.flipped(),
                pc.fold().map(s -> mapped(s, m)).orElse(null), pc.grain().map(s -> mapped(s, m)).orElse(null),
                pc.placement3d().orElse(null));
        double[] c2 = np.toLayout(cx, cy, new double[2]);
        np = np.withLayout(c[0] - c2[0], c[1] - c2[1], normalized(rot));
        List<Seam> seams = new ArrayList<>();
        for (Seam s : p.seams()) {
            Seam t = s;
            if (t.pieceA() == piece) {
                t = new Seam(t.pieceA(), n - 1 - t.edgeA(), 1 - t.a1(), 1 - t.a0(), t.pieceB(), t.edgeB(), t.b0(), t.b1(), !t.reversed());
            }
            if (t.pieceB() == piece) {
                t = new Seam(t.pieceA(), t.edgeA(), t.a0(), t.a1(), t.pieceB(), n - 1 - t.edgeB(), 1 - t.b1(), 1 - t.b0(), !t.reversed());
            }
            seams.add(t);
        }
        List<Stroke2D> strokes = mapStrokes(p.strokes(), piece, xy -> transform(xy, m));
        return new Pattern(replaced(p.pieces(), piece, np), seams, strokes);
    }

    /**
     * Scales a piece about the centre of its bounding box; its strokes, fold and grain lines scale with
     * it. Seams keep their spans (fractions of edge length).
     *
     * @param p      the pattern
     * @param piece  piece index
     * @param factor scale factor, > 0
     * @return the new pattern
     * @throws IllegalArgumentException when the factor is not positive and finite
     */
    public static Pattern scale(Pattern p, int piece, double factor) {
        if (!(factor > 0 && Double.isFinite(factor))) throw new IllegalArgumentException("scale factor must be positive: " + factor);
        Piece pc = p.pieces().get(piece);
        double[] box = bounds(pc.outline());
        double cx = 0.5 * (box[0] + box[2]), cy = 0.5 * (box[1] + box[3]);
        double[] m = {factor, 0, (1 - factor) * cx, 0, factor, (1 - factor) * cy};
        Piece np = pc.withOutline(pc.outline().transformed(m))
                .withFold(pc.fold().map(s -> mapped(s, m)).orElse(null))
                .withGrain(pc.grain().map(s -> mapped(s, m)).orElse(null));
        List<Stroke2D> strokes = mapStrokes(p.strokes(), piece, xy -> transform(xy, m));
        return new Pattern(replaced(p.pieces(), piece, np), p.seams(), strokes);
    }

    /**
     * Rotates a piece in the layout about a layout point.
     *
     * @param p     the pattern
     * @param piece piece index
     * @param angle radians counter-clockwise
     * @param cx    pivot x, layout metres
     * @param cy    pivot y, layout metres
     * @return the new pattern
     */
    public static Pattern rotate(Pattern p, int piece, double angle, double cx, double cy) {
        Piece pc = p.pieces().get(piece);
        double c = Math.cos(angle), s = Math.sin(angle);
        double dx = pc.tx() - cx, dy = pc.ty() - cy;
        return p.withPiece(piece, pc.withLayout(cx + c * dx - s * dy, cy + s * dx + c * dy, normalized(pc.rotation() + angle)));
    }

    /**
     * Appends a copy of a piece (no seams, no strokes), moved in the layout and named after the original
     * with the first free number ("front 2", "front 3", ...).
     *
     * @param p     the pattern
     * @param piece piece index
     * @param dx    layout offset x, metres
     * @param dy    layout offset y, metres
     * @return the new pattern; the copy is its last piece
     */
    public static Pattern duplicate(Pattern p, int piece, double dx, double dy) {
        Piece pc = p.pieces().get(piece);
        String base = pc.name().replaceFirst(" \\d+$", "");
        int k = 2;
        while (p.indexOf(base + " " + k) >= 0) k++;
        return p.withPieceAdded(pc.withName(base + " " + k).withLayout(pc.tx() + dx, pc.ty() + dy, pc.rotation()));
    }

    /**
     * The axis-aligned bounds of an outline's curves (control points included, so a curve's box is never
     * smaller than the curve).
     *
     * @param o the outline
     * @return {minX, minY, maxX, maxY}
     */
    public static double[] bounds(Outline o) {
        double[] b = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (Edge e : o.edges()) {
            include(b, e.x0(), e.y0());
            if (e.isCubic()) {
                include(b, e.c1x(), e.c1y());
                include(b, e.c2x(), e.c2y());
            }
        }
        return b;
    }

    private static void include(double[] b, double x, double y) {
        b[0] = Math.min(b[0], x);
        b[1] = Math.min(b[1], y);
        b[2] = Math.max(b[2], x);
        b[3] = Math.max(b[3], y);
    }

    /** Maps the sides of a seam that lie on the edited piece; a side the map cannot place is split first. */
    private static void mapSeam(Seam s, int piece, SideMap map, double splitAt, List<Seam> out) {
        Side a = s.pieceA() == piece ? map.map(new Side(s.edgeA(), s.a0(), s.a1())) : new Side(s.edgeA(), s.a0(), s.a1());
        if (a == null) {
            for (Seam part : splitA(s, (splitAt - s.a0()) / (s.a1() - s.a0()))) mapSeam(part, piece, map, splitAt, out);
            return;
        }
        Side b = s.pieceB() == piece ? map.map(new Side(s.edgeB(), s.b0(), s.b1())) : new Side(s.edgeB(), s.b0(), s.b1());
        if (b == null) {
            Seam flipped = swap(s);
            for (Seam part : splitA(flipped, (splitAt - flipped.a0()) / (flipped.a1() - flipped.a0()))) {
                mapSeam(swap(part), piece, map, splitAt, out);
            }
            return;
        }
        out.add(new Seam(s.pieceA(), a.edge(), a.s0(), a.s1(), s.pieceB(), b.edge(), b.s0(), b.s1(), s.reversed()));
    }

    /** Splits a seam at fraction u of its A span; B's span is divided so matched points stay matched. */
    private static Seam[] splitA(Seam s, double u) {
        double am = s.a0() + u * (s.a1() - s.a0());
        double bm = s.reversed() ? s.b1() - u * (s.b1() - s.b0()) : s.b0() + u * (s.b1() - s.b0());
        if (s.reversed()) {
            return new Seam[] {
                new Seam(s.pieceA(), s.edgeA(), s.a0(), am, s.pieceB(), s.edgeB(), bm, s.b1(), true),
                new Seam(s.pieceA(), s.edgeA(), am, s.a1(), s.pieceB(), s.edgeB(), s.b0(), bm, true)};
        }
        return new Seam[] {
            new Seam(s.pieceA(), s.edgeA(), s.a0(), am, s.pieceB(), s.edgeB(), s.b0(), bm, false),
            new Seam(s.pieceA(), s.edgeA(), am, s.a1(), s.pieceB(), s.edgeB(), bm, s.b1(), false)};
    }

    private static Seam swap(Seam s) {
        return new Seam(s.pieceB(), s.edgeB(), s.b0(), s.b1(), s.pieceA(), s.edgeA(), s.a0(), s.a1(), s.reversed());
    }

    private static List<Piece> replaced(List<Piece> pieces, int i, Piece np) {
        List<Piece> out = new ArrayList<>(pieces);
        out.set(i, np);
        return out;
    }

    private static List<Stroke2D> mapStrokes(List<Stroke2D> strokes, int piece, UnaryOperator<float[]> f) {
        List<Stroke2D> out = new ArrayList<>(strokes.size());
        for (Stroke2D s : strokes) out.add(s.piece() == piece ? new Stroke2D(piece, f.apply(s.points()), s.order()) : s);
        return out;
    }

    private static float[] transform(float[] xy, double[] m) {
        float[] out = new float[xy.length];
        for (int i = 0; i < xy.length; i += 2) {
            out[i] = (float) (m[0] * xy[i] + m[1] * xy[i + 1] + m[2]);
            out[i + 1] = (float) (m[3] * xy[i] + m[4] * xy[i + 1] + m[5]);
        }
        return out;
    }

    private static Segment2D mapped(Segment2D s, double[] m) {
        return new Segment2D(m[0] * s.x0() + m[1] * s.y0() + m[2], m[3] * s.x0() + m[4] * s.y0() + m[5],
                m[0] * s.x1() + m[1] * s.y1() + m[2], m[3] * s.x1() + m[4] * s.y1() + m[5]);
    }

    private static double normalized(double a) {
        return Math.IEEEremainder(a, 2 * Math.PI);
    }
}
