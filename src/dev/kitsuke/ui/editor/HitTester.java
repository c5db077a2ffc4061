package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import dev.kitsuke.pattern.Stroke2D;
import java.awt.geom.Path2D;

/**
 * Finds what lies under a layout point (metres): pieces, outline points, curve handles, edges, strokes
 * and seams. Later pieces are drawn on top, so they are hit first. Tolerances are in metres (a few
 * pixels at the current zoom).
 */
public final class HitTester {
    private static final int EDGE_SAMPLES = 48;

    private HitTester() {
    }

    /**
     * An outline point.
     *
     * @param piece  piece index
     * @param vertex vertex index
     */
    public record VertexHit(int piece, int vertex) {
    }

    /**
     * A point on an edge.
     *
     * @param piece    piece index
     * @param edge     edge index
     * @param t        curve parameter of the nearest point
     * @param distance distance from the query point, metres
     */
    public record EdgeHit(int piece, int edge, double t, double distance) {
    }

    /**
     * A control point of a curved edge.
     *
     * @param piece  piece index
     * @param edge   edge index
     * @param second false for the control point next to the edge's start, true for the one next to its end
     */
    public record HandleHit(int piece, int edge, boolean second) {
    }

    /**
     * @param pc a piece
     * @return its outline placed in the layout, curves kept exact
     */
    public static Path2D.Double layoutPath(Piece pc) {
        Path2D.Double path = new Path2D.Double();
        double[] a = new double[2], b = new double[2], c = new double[2];
        Outline o = pc.outline();
        pc.toLayout(o.vertexX(0), o.vertexY(0), a);
        path.moveTo(a[0], a[1]);
        for (Edge e : o.edges()) {
            pc.toLayout(e.x1(), e.y1(), a);
            if (e.isCubic()) {
                pc.toLayout(e.c1x(), e.c1y(), b);
                pc.toLayout(e.c2x(), e.c2y(), c);
                path.curveTo(b[0], b[1], c[0], c[1], a[0], a[1]);
            } else {
                path.lineTo(a[0], a[1]);
            }
        }
        path.closePath();
        return path;
    }

    /**
     * @param p the pattern
     * @param x layout x
     * @param y layout y
     * @return the topmost piece containing the point, or -1
     */
    public static int pieceAt(Pattern p, double x, double y) {
        for (int i = p.pieces().size() - 1; i >= 0; i--) if (layoutPath(p.pieces().get(i)).contains(x, y)) return i;
        return -1;
    }

    /**
     * @param p         the pattern
     * @param x         layout x
     * @param y         layout y
     * @param tolerance metres
     * @param onlyPiece a piece index to search alone, or -1 for all
     * @return the nearest outline point within the tolerance, or null
     */
    public static VertexHit vertexAt(Pattern p, double x, double y, double tolerance, int onlyPiece) {
        VertexHit best = null;
        double bd = tolerance;
        double[] q = new double[2];
        for (int i = p.pieces().size() - 1; i >= 0; i--) {
            if (onlyPiece >= 0 && i != onlyPiece) continue;
            Piece pc = p.pieces().get(i);
            for (int v = 0; v < pc.outline().size(); v++) {
                pc.toLayout(pc.outline().vertexX(v), pc.outline().vertexY(v), q);
                double d = Math.hypot(q[0] - x, q[1] - y);
                if (d < bd) {
                    bd = d;
                    best = new VertexHit(i, v);
                }
            }
        }
        return best;
    }

    /**
     * @param p         the pattern
     * @param piece     the piece whose curve handles to search
     * @param x         layout x
     * @param y         layout y
     * @param tolerance metres
     * @return the nearest control point of a curved edge within the tolerance, or null
     */
    public static HandleHit handleAt(Pattern p, int piece, double x, double y, double tolerance) {
        Piece pc = p.pieces().get(piece);
        HandleHit best = null;
        double bd = tolerance;
        double[] q = new double[2];
        for (int e = 0; e < pc.outline().size(); e++) {
            Edge ed = pc.outline().edge(e);
            if (!ed.isCubic()) continue;
            for (int k = 0; k < 2; k++) {
                if (k == 0) pc.toLayout(ed.c1x(), ed.c1y(), q); else pc.toLayout(ed.c2x(), ed.c2y(), q);
                double d = Math.hypot(q[0] - x, q[1] - y);
                if (d < bd) {
                    bd = d;
                    best = new HandleHit(piece, e, k == 1);
                }
            }
        }
        return best;
    }

    /**
     * @param p         the pattern
     * @param x         layout x
     * @param y         layout y
     * @param tolerance metres
     * @return the nearest edge point within the tolerance (topmost piece on ties), or null
     */
    public static EdgeHit edgeAt(Pattern p, double x, double y, double tolerance) {
        EdgeHit best = null;
        for (int i = p.pieces().size() - 1; i >= 0; i--) {
            Piece pc = p.pieces().get(i);
            double[] local = pc.fromLayout(x, y, new double[2]);
            for (int e = 0; e < pc.outline().size(); e++) {
                EdgeHit h = nearestOnEdge(i, e, pc.outline().edge(e), local[0], local[1]);
                if (h.distance() <= tolerance && (best == null || h.distance() < best.distance() - 1e-12)) best = h;
            }
        }
        return best;
    }

    /** Nearest point by sampling, then golden-section refinement around the best sample (rotation keeps distances). */
    private static EdgeHit nearestOnEdge(int piece, int edge, Edge e, double x, double y) {
        double[] q = new double[2];
        int bk = 0;
        double bd = Double.POSITIVE_INFINITY;
        for (int k = 0; k <= EDGE_SAMPLES; k++) {
            e.point((double) k / EDGE_SAMPLES, q);
            double d = Math.hypot(q[0] - x, q[1] - y);
            if (d < bd) {
                bd = d;
                bk = k;
            }
        }
        double lo = Math.max(0, (bk - 1.0) / EDGE_SAMPLES), hi = Math.min(1, (bk + 1.0) / EDGE_SAMPLES);
        double g = (Math.sqrt(5) - 1) / 2;
        for (int it = 0; it < 40; it++) {
            double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
            e.point(m1, q);
            double d1 = Math.hypot(q[0] - x, q[1] - y);
            e.point(m2, q);
            double d2 = Math.hypot(q[0] - x, q[1] - y);
            if (d1 < d2) hi = m2; else lo = m1;
        }
        double t = 0.5 * (lo + hi);
        e.point(t, q);
        return new EdgeHit(piece, edge, t, Math.hypot(q[0] - x, q[1] - y));
    }

    /**
     * @param p         the pattern
     * @param x         layout x
     * @param y         layout y
     * @param tolerance metres
     * @return the index of the nearest stroke within the tolerance (the latest on ties), or -1
     */
    public static int strokeAt(Pattern p, double x, double y, double tolerance) {
        int best = -1;
        double bd = tolerance;
        double[] a = new double[2], b = new double[2];
        for (int s = p.strokes().size() - 1; s >= 0; s--) {
            Stroke2D st = p.strokes().get(s);
            Piece pc = p.pieces().get(st.piece());
            for (int k = 0; k + 1 < st.pointCount(); k++) {
                pc.toLayout(st.x(k), st.y(k), a);
                pc.toLayout(st.x(k + 1), st.y(k + 1), b);
                double d = segmentDistance(x, y, a[0], a[1], b[0], b[1]);
                if (d < bd) {
                    bd = d;
                    best = s;
                }
            }
        }
        return best;
    }

    /**
     * @param p         the pattern
     * @param x         layout x
     * @param y         layout y
     * @param tolerance metres
     * @return the index of the seam whose sewn span (on either side) passes nearest within the tolerance, or -1
     */
    public static int seamAt(Pattern p, double x, double y, double tolerance) {
        int best = -1;
        double bd = tolerance;
        for (int s = 0; s < p.seams().size(); s++) {
            Seam m = p.seams().get(s);
            double d = Math.min(spanDistance(p, m.pieceA(), m.edgeA(), m.a0(), m.a1(), x, y),
                    spanDistance(p, m.pieceB(), m.edgeB(), m.b0(), m.b1(), x, y));
            if (d < bd) {
                bd = d;
                best = s;
            }
        }
        return best;
    }

    private static double spanDistance(Pattern p, int piece, int edge, double f0, double f1, double x, double y) {
        Piece pc = p.pieces().get(piece);
        Edge e = pc.outline().edge(edge);
        double[] a = new double[2], b = new double[2];
        double best = Double.POSITIVE_INFINITY;
        int n = 24;
        pc.toLayout(pointAt(e, f0, a)[0], a[1], a);
        for (int k = 1; k <= n; k++) {
            pointAt(e, f0 + (f1 - f0) * k / n, b);
            pc.toLayout(b[0], b[1], b);
            best = Math.min(best, segmentDistance(x, y, a[0], a[1], b[0], b[1]));
            a[0] = b[0];
            a[1] = b[1];
        }
        return best;
    }

    /**
     * @param e    an edge
     * @param f    fraction of its arc length
     * @param dest 2 doubles
     * @return dest, the point at that arc-length fraction in the piece's frame
     */
    public static double[] pointAt(Edge e, double f, double[] dest) {
        return e.point(e.parameterAt(f), dest);
    }

    /**
     * @return the distance from (px, py) to the segment (ax, ay)-(bx, by)
     * @param px point x
     * @param py point y
     * @param ax segment start x
     * @param ay segment start y
     * @param bx segment end x
     * @param by segment end y
     */
    public static double segmentDistance(double px, double py, double ax, double ay, double bx, double by) {
        double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
        double t = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / l2)) : 0;
        return Math.hypot(px - ax - t * dx, py - ay - t * dy);
    }
}
