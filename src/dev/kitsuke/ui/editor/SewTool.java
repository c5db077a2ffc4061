package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.event.MouseEvent;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import javax.swing.SwingUtilities;

/**
 * Sews two edges: click an edge of one piece, then an edge of the same or another piece. The ends
 * nearest the two clicks meet, so the orientation is what the user points at; while choosing the
 * second edge the seam is previewed with thin lines joining the points it will match. Escape forgets
 * the first edge. An edge already sewn is refused.
 */
public final class SewTool extends PatternTool {
    private HitTester.EdgeHit first, hover;

    /** @param ctx the editor */
    public SewTool(EditorContext ctx) {
        super(ctx);
    }

    @Override
    public String label() {
        return "Sew";
    }

    @Override
    public String tooltip() {
        return "<html><b>Sew edges (W)</b><br>Click an edge, then the edge to sew it to (same or another piece).<br>"
                + "The ends nearest your two clicks meet; thin lines preview the matched points.<br>"
                + "Select a seam and press O to reverse it. Lengths differing by more than 1% are flagged.</html>";
    }

    @Override
    public ToolIcons.Glyph glyph() {
        return ToolIcons.Glyph.SEW;
    }

    @Override
    public char shortcut() {
        return 'W';
    }

    @Override
    public String hint() {
        return "Sew: click the first edge near the end that should meet";
    }

    /** @return the first edge picked, or null */
    public HitTester.EdgeHit first() {
        return first;
    }

    @Override
    public void pressed(MouseEvent e, Point2D p) {
        if (!SwingUtilities.isLeftMouseButton(e)) return;
        Pattern pat = ctx.document().pattern();
        HitTester.EdgeHit h = HitTester.edgeAt(pat, p.getX(), p.getY(), hitTolerance());
        if (h == null) {
            ctx.status(first == null ? "Click on a piece's edge to start a seam" : "Click on the edge to sew it to (Escape cancels)");
            return;
        }
        String sewn = sewnBy(pat, h.piece(), h.edge());
        if (sewn != null) {
            ctx.refuse("Edge " + (h.edge() + 1) + " of '" + pat.pieces().get(h.piece()).name() + "' is already sewn (" + sewn + "); delete that seam first");
            return;
        }
        if (first == null) {
            first = h;
            ctx.status(String.format("First edge: edge %d of '%s' (%.1f cm). Now click the edge to sew it to",
                    h.edge() + 1, pat.pieces().get(h.piece()).name(), edge(pat, h).length() * 100));
            ctx.repaint();
            return;
        }
        sew(first, h);
    }

    /**
     * Sews two picked edges, the ends nearest the picks meeting.
     *
     * @param a the first pick
     * @param b the second pick
     * @return true when the seam was added
     */
    public boolean sew(HitTester.EdgeHit a, HitTester.EdgeHit b) {
        Pattern pat = ctx.document().pattern();
        if (a.piece() == b.piece() && a.edge() == b.edge()) {
            ctx.refuse("An edge cannot be sewn to itself; pick another edge");
            return false;
        }
        Seam s = seamFor(pat, a, b);
        first = null;
        if (!commit("Sew edges", pat.withSeamAdded(s))) return false;
        Pattern q = ctx.document().pattern();
        ctx.select(Selection.ofSeam(q.seams().size() - 1));
        ctx.status("Sewn: " + describe(q, s) + (s.lengthsDiffer(q) ? "  \u2014 lengths differ by more than 1%" : ""));
        return true;
    }

    /**
     * The seam joining two picked edges: the end of each edge nearest its pick meets the other's.
     *
     * @param p a pattern
     * @param a first pick
     * @param b second pick
     * @return the seam (whole edges)
     */
    public static Seam seamFor(Pattern p, HitTester.EdgeHit a, HitTester.EdgeHit b) {
        boolean aNearStart = arcFraction(edge(p, a), a.t()) < 0.5;
        boolean bNearStart = arcFraction(edge(p, b), b.t()) < 0.5;
        return Seam.of(a.piece(), a.edge(), b.piece(), b.edge(), aNearStart != bNearStart);
    }

    private static double arcFraction(Edge e, double t) {
        if (t <= 0 || t >= 1) return t;
        double l = e.length();
        return l > 0 ? e.split(t)[0].length() / l : t;
    }

    private static Edge edge(Pattern p, HitTester.EdgeHit h) {
        return p.pieces().get(h.piece()).outline().edge(h.edge());
    }

    /** @return a short name of the seam already sewing that edge, or null */
    private static String sewnBy(Pattern p, int piece, int edge) {
        for (int i = 0; i < p.seams().size(); i++) {
            Seam s = p.seams().get(i);
            if (s.pieceA() == piece && s.edgeA() == edge || s.pieceB() == piece && s.edgeB() == edge) return "seam " + (i + 1);
        }
        return null;
    }

    /**
     * @param p a pattern
     * @param s one of its seams
     * @return "'front' edge 2 (30.0 cm) to 'back' edge 4 (30.0 cm), top end to top end"
     */
    public static String describe(Pattern p, Seam s) {
        double[] a = ends(p, s.pieceA(), s.edgeA(), s.a0(), s.a1());
        double[] b = s.reversed() ? ends(p, s.pieceB(), s.edgeB(), s.b1(), s.b0()) : ends(p, s.pieceB(), s.edgeB(), s.b0(), s.b1());
        return String.format("'%s' edge %d (%.1f cm) to '%s' edge %d (%.1f cm), %s end to %s end",
                p.pieces().get(s.pieceA()).name(), s.edgeA() + 1, s.lengthA(p) * 100,
                p.pieces().get(s.pieceB()).name(), s.edgeB() + 1, s.lengthB(p) * 100, side(a), side(b));
    }

    /** The layout points of a span's two ends, the one that meets A's start first: [x0, y0, x1, y1]. */
    private static double[] ends(Pattern p, int piece, int edge, double from, double to) {
        Piece pc = p.pieces().get(piece);
        double[] a = HitTester.pointAt(pc.outline().edge(edge), from, new double[2]);
        double[] b = HitTester.pointAt(pc.outline().edge(edge), to, new double[2]);
        pc.toLayout(a[0], a[1], a);
        pc.toLayout(b[0], b[1], b);
        return new double[] {a[0], a[1], b[0], b[1]};
    }

    /** Where a span's first end lies against its other end, as seen in the editor (y up): top, bottom, left or right. */
    private static String side(double[] ends) {
        double dx = ends[0] - ends[2], dy = ends[1] - ends[3];
        if (Math.abs(dy) >= Math.abs(dx)) return dy >= 0 ? "top" : "bottom";
        return dx < 0 ? "left" : "right";
    }

    @Override
    public void moved(MouseEvent e, Point2D p) {
        hover = HitTester.edgeAt(ctx.document().pattern(), p.getX(), p.getY(), hitTolerance());
        ctx.repaint();
    }

    @Override
    public boolean cancel() {
        if (first == null) return false;
        first = null;
        ctx.status("Seam cancelled");
        ctx.repaint();
        return true;
    }

    @Override
    public void paint(Graphics2D g, ViewTransform view) {
        Pattern pat = ctx.document().pattern();
        if (hover != null && !valid(pat, hover)) hover = null;
        if (first != null && !valid(pat, first)) first = null;
        g.setStroke(new BasicStroke(4f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        if (hover != null) {
            g.setColor(EditorStyle.alpha(EditorStyle.SELECTION, 150));
            g.draw(edgePath(pat, hover, view));
        }
        if (first != null) {
            g.setColor(EditorStyle.SELECTION);
            g.draw(edgePath(pat, first, view));
            if (hover != null && !(hover.piece() == first.piece() && hover.edge() == first.edge())) {
                Pattern preview = pat.withSeamAdded(seamFor(pat, first, hover));
                PatternLayer.paintSeamLines(g, view, preview, preview.seams().get(preview.seams().size() - 1), EditorStyle.SELECTION, 8, 200);
            }
        }
    }

    private static boolean valid(Pattern p, HitTester.EdgeHit h) {
        return h.piece() < p.pieces().size() && h.edge() < p.pieces().get(h.piece()).outline().size();
    }

    private static java.awt.Shape edgePath(Pattern p, HitTester.EdgeHit h, ViewTransform view) {
        Piece pc = p.pieces().get(h.piece());
        Edge e = pc.outline().edge(h.edge());
        Path2D.Double path = new Path2D.Double();
        double[] q = new double[2];
        for (int k = 0; k <= 32; k++) {
            e.point(k / 32.0, q);
            pc.toLayout(q[0], q[1], q);
            if (k == 0) path.moveTo(q[0], q[1]); else path.lineTo(q[0], q[1]);
        }
        return view.toScreen().createTransformedShape(path);
    }
}
