package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.PatternEdits;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import dev.kitsuke.pattern.Segment2D;
import dev.kitsuke.pattern.Stroke2D;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.Shape;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;

/**
 * Draws the pattern as in the paper's editor: pieces filled with the colour of the side facing the
 * viewer (front or back, the 3D view's two cloth colours), the mesh wireframe when shown, seams as
 * thin lines joining the points they match with both lengths labelled (in the warning colour when they
 * differ by more than 1%), and the numbered correspondence strokes; the selection highlighted.
 */
public final class PatternLayer implements CanvasLayer {
    private static final int FILL_ALPHA = 165;
    /** Seam sides further apart than this (metres) are joined by three lines only, unless selected. */
    private static final double FAR_SEAM = 0.15;
    private final EditorContext ctx;
    private final MeshOverlay mesh;

    /**
     * @param ctx  the editor (pattern, preview and selection)
     * @param mesh the wireframe, drawn over the fills
     */
    public PatternLayer(EditorContext ctx, MeshOverlay mesh) {
        this.ctx = ctx;
        this.mesh = mesh;
    }

    @Override
    public void paint(Graphics2D g, ViewTransform view) {
        Pattern p = ctx.pattern();
        Selection sel = ctx.selection().validIn(p);
        // a drag that would be refused shows the selected pieces in the warning colour
        boolean invalid = ctx.preview() != null && PatternDocument.problem(ctx.document().pattern(), p).isPresent();
        for (int i = 0; i < p.pieces().size(); i++) paintFill(g, view, p.pieces().get(i));
        if (mesh.showsPattern(p)) mesh.paint(g, view);
        for (int i = 0; i < p.pieces().size(); i++) paintOutline(g, view, p.pieces().get(i), sel.hasPiece(i), invalid && sel.hasPiece(i));
        if (sel.pieces().size() == 1) paintEdgeNumbers(g, view, p.pieces().get(sel.pieces().get(0)));
        // one placer for every label, so that none covers another, a stroke's number or its arrowhead
        // (pieces laid out close together, a stroke started at a piece's middle, or a view zoomed out)
        LabelPlacer labels = new LabelPlacer();
        StrokeEnds[] ends = new StrokeEnds[p.strokes().size()];
        for (int s = 0; s < ends.length; s++) {
            ends[s] = StrokeEnds.of(view, p, p.strokes().get(s));
            ends[s].reserve(labels);
        }
        for (int s = 0; s < p.seams().size(); s++) paintSeam(g, view, p, s, s == sel.seam(), labels);
        for (int s = 0; s < ends.length; s++) paintStrokeLine(g, view, p, p.strokes().get(s), s == sel.stroke());
        for (Piece pc : p.pieces()) paintName(g, view, pc, labels);
        // numbers and arrowheads last: readable even where a label found no free place
        for (int s = 0; s < ends.length; s++) ends[s].paint(g, p.strokes().get(s).order(), s == sel.stroke());
    }

    private static void paintFill(Graphics2D g, ViewTransform view, Piece pc) {
        Shape s = view.toScreen().createTransformedShape(HitTester.layoutPath(pc));
        g.setColor(EditorStyle.alpha(pc.flipped() ? EditorStyle.BACK : EditorStyle.FRONT, FILL_ALPHA));
        g.fill(s);
    }

    private static void paintOutline(Graphics2D g, ViewTransform view, Piece pc, boolean selected, boolean invalid) {
        Shape s = view.toScreen().createTransformedShape(HitTester.layoutPath(pc));
        g.setColor(invalid ? EditorStyle.WARNING : selected ? EditorStyle.SELECTION : EditorStyle.OUTLINE);
        g.setStroke(new BasicStroke(selected || invalid ? 2.5f : 1.3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(s);
        g.setStroke(EditorStyle.DASHED);
        pc.fold().ifPresent(f -> g.draw(segment(view, pc, f)));
        pc.grain().ifPresent(gr -> {
            g.setStroke(new BasicStroke(1f));
            g.draw(segment(view, pc, gr));
        });
    }

    /** Numbers the edges of the selected piece (1-based, as the status bar names them), just inside each edge's middle. */
    private static void paintEdgeNumbers(Graphics2D g, ViewTransform view, Piece pc) {
        double[] q = new double[2], d = new double[2];
        Point2D s = new Point2D.Double();
        double inset = 12 / view.scale();
        double sign = pc.outline().isCounterClockwise() ? 1 : -1;
        for (int e = 0; e < pc.outline().size(); e++) {
            Edge ed = pc.outline().edge(e);
            double t = ed.parameterAt(0.5);
            ed.point(t, q);
            ed.derivative(t, d);
            double len = Math.hypot(d[0], d[1]);
            if (len == 0) continue;
            // the left normal points inside a counter-clockwise loop
            pc.toLayout(q[0] - sign * d[1] / len * inset, q[1] + sign * d[0] / len * inset, q);
            view.toScreen(q[0], q[1], s);
            EditorStyle.paintLabel(g, Integer.toString(e + 1), s.getX(), s.getY(), EditorStyle.SELECTION, EditorStyle.FONT);
        }
    }

    private static Shape segment(ViewTransform view, Piece pc, Segment2D s) {
        double[] a = pc.toLayout(s.x0(), s.y0(), new double[2]), b = pc.toLayout(s.x1(), s.y1(), new double[2]);
        return new Line2D.Double(view.toScreen(a[0], a[1], new Point2D.Double()), view.toScreen(b[0], b[1], new Point2D.Double()));
    }

    private static void paintName(Graphics2D g, ViewTransform view, Piece pc, LabelPlacer names) {
        double[] b = PatternEdits.bounds(pc.outline());
        double[] c = pc.toLayout(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), new double[2]);
        Point2D s = view.toScreen(c[0], c[1], new Point2D.Double());
        String name = pc.name();
        // a name wider than its piece on screen (FreeSewing's 'teagan.sleeve') loses its prefix, which a scenario need not give either
        int dot = name.lastIndexOf('.');
        double wide = Math.max(b[2] - b[0], b[3] - b[1]) * view.scale();
        if (dot > 0 && dot < name.length() - 1 && g.getFontMetrics(EditorStyle.BOLD).stringWidth(name) + 12 > wide) name = name.substring(dot + 1);
        names.paint(g, pc.flipped() ? name + "  \u00b7  back side up" : name, s.getX(), s.getY(), EditorStyle.LABEL, EditorStyle.BOLD);
    }

    private static void paintSeam(Graphics2D g, ViewTransform view, Pattern p, int index, boolean selected, LabelPlacer labels) {
        Seam m = p.seams().get(index);
        Color c = selected ? EditorStyle.SELECTION : m.lengthsDiffer(p) ? EditorStyle.WARNING : EditorStyle.SEAM;
        g.setColor(EditorStyle.alpha(c, 200));
        g.setStroke(new BasicStroke(selected ? 4f : 3f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(span(view, p, m.pieceA(), m.edgeA(), m.a0(), m.a1()));
        g.draw(span(view, p, m.pieceB(), m.edgeB(), m.b0(), m.b1()));
        double[] a = spanPoint(p, m.pieceA(), m.edgeA(), m.a0() + 0.5 * (m.a1() - m.a0()));
        double[] b = spanPoint(p, m.pieceB(), m.edgeB(), m.b0() + 0.5 * (m.b1() - m.b0()));
        // seams between pieces far apart get only their end and middle lines, so the layout stays readable
        boolean far = Math.hypot(a[0] - b[0], a[1] - b[1]) > FAR_SEAM && !selected;
        paintSeamLines(g, view, p, m, c, far ? 2 : lineCount(p, m), far ? 80 : 170);
        Point2D sa = view.toScreen(a[0], a[1], new Point2D.Double()), sb = view.toScreen(b[0], b[1], new Point2D.Double());
        String text = String.format("%d: %.1f | %.1f cm%s", index + 1, m.lengthA(p) * 100, m.lengthB(p) * 100,
                m.lengthsDiffer(p) ? String.format("  \u26a0 %.1f%%", m.mismatch(p) * 100) : "");
        Color fg = m.lengthsDiffer(p) ? EditorStyle.WARNING : selected ? EditorStyle.SELECTION : EditorStyle.LABEL;
        if (far) {
            labels.paint(g, text, sa.getX(), sa.getY(), fg, EditorStyle.FONT);
            labels.paint(g, Integer.toString(index + 1), sb.getX(), sb.getY(), fg, EditorStyle.FONT);
        } else {
            labels.paint(g, text, 0.5 * (sa.getX() + sb.getX()), 0.5 * (sa.getY() + sb.getY()), fg, EditorStyle.FONT);
        }
    }

    private static int lineCount(Pattern p, Seam m) {
        return Math.max(5, Math.min(24, (int) Math.ceil(Math.max(m.lengthA(p), m.lengthB(p)) / 0.03)));
    }

    /**
     * Draws a seam as thin lines joining the points it matches, the pair at the start of the A span
     * marked with dots so the orientation reads at a glance.
     *
     * @param g     graphics in screen pixels
     * @param view  the view
     * @param p     the pattern
     * @param m     one of its seams
     * @param color line colour
     * @param n     number of intervals: n + 1 lines, evenly spaced along the seam
     * @param alpha line opacity, 0..255
     */
    public static void paintSeamLines(Graphics2D g, ViewTransform view, Pattern p, Seam m, Color color, int n, int alpha) {
        g.setColor(EditorStyle.alpha(color, alpha));
        g.setStroke(new BasicStroke(0.8f));
        Point2D sa = new Point2D.Double(), sb = new Point2D.Double();
        for (int k = 0; k <= n; k++) {
            double u = (double) k / n;
            double[] a = spanPoint(p, m.pieceA(), m.edgeA(), m.a0() + u * (m.a1() - m.a0()));
            double fb = m.reversed() ? 1 - u : u;
            double[] b = spanPoint(p, m.pieceB(), m.edgeB(), m.b0() + fb * (m.b1() - m.b0()));
            view.toScreen(a[0], a[1], sa);
            view.toScreen(b[0], b[1], sb);
            g.draw(new Line2D.Double(sa, sb));
            if (k == 0) {
                g.fill(new Ellipse2D.Double(sa.getX() - 3, sa.getY() - 3, 6, 6));
                g.fill(new Ellipse2D.Double(sb.getX() - 3, sb.getY() - 3, 6, 6));
            }
        }
    }

    private static double[] spanPoint(Pattern p, int piece, int edge, double f) {
        Piece pc = p.pieces().get(piece);
        double[] q = HitTester.pointAt(pc.outline().edge(edge), f, new double[2]);
        return pc.toLayout(q[0], q[1], q);
    }

    private static Shape span(ViewTransform view, Pattern p, int piece, int edge, double f0, double f1) {
        Piece pc = p.pieces().get(piece);
        Edge e = pc.outline().edge(edge);
        Path2D.Double path = new Path2D.Double();
        double[] q = new double[2];
        int n = e.isCubic() ? 32 : 1;
        for (int k = 0; k <= n; k++) {
            HitTester.pointAt(e, f0 + (f1 - f0) * k / n, q);
            pc.toLayout(q[0], q[1], q);
            if (k == 0) path.moveTo(q[0], q[1]); else path.lineTo(q[0], q[1]);
        }
        return view.toScreen().createTransformedShape(path);
    }

    private static void paintStrokeLine(Graphics2D g, ViewTransform view, Pattern p, Stroke2D s, boolean selected) {
        Piece pc = p.pieces().get(s.piece());
        Path2D.Double path = new Path2D.Double();
        double[] q = new double[2];
        for (int k = 0; k < s.pointCount(); k++) {
            pc.toLayout(s.x(k), s.y(k), q);
            if (k == 0) path.moveTo(q[0], q[1]); else path.lineTo(q[0], q[1]);
        }
        g.setColor(selected ? EditorStyle.SELECTION : EditorStyle.STROKE);
        g.setStroke(new BasicStroke(selected ? 3.5f : 2.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(view.toScreen().createTransformedShape(path));
    }
}
