package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import javax.swing.SwingUtilities;

/**
 * Selects and moves: a click selects the stroke, seam or piece under the cursor (Shift adds or removes
 * a piece); dragging a piece moves the selected pieces, the outline point nearest the grab snapping to
 * other pieces' points and the grid; dragging on empty space selects the pieces inside the rectangle.
 */
public final class SelectTool extends PatternTool {
    private Point2D.Double start;
    private double anchorX, anchorY;
    private boolean moving;
    private Rectangle2D.Double band;
    private int hover = -1;

    /** @param ctx the editor */
    public SelectTool(EditorContext ctx) {
        super(ctx);
    }

    @Override
    public String label() {
        return "Select";
    }

    @Override
    public String tooltip() {
        return "<html><b>Select and move (V)</b><br>Click a piece, seam or stroke to select it; Shift+click adds pieces.<br>"
                + "Drag a piece to move the selection; drag on empty space to select by rectangle.<br>Arrows nudge 1 mm (Shift: 1 cm).</html>";
    }

    @Override
    public ToolIcons.Glyph glyph() {
        return ToolIcons.Glyph.SELECT;
    }

    @Override
    public char shortcut() {
        return 'V';
    }

    @Override
    public String hint() {
        return "Select: click to select, drag to move, drag on empty space to select by rectangle";
    }

    @Override
    public java.awt.Cursor cursor() {
        return java.awt.Cursor.getDefaultCursor();
    }

    @Override
    public void pressed(MouseEvent e, Point2D p) {
        if (!SwingUtilities.isLeftMouseButton(e)) return;
        Pattern pat = ctx.document().pattern();
        double tol = hitTolerance();
        start = new Point2D.Double(p.getX(), p.getY());
        moving = false;
        band = null;
        int stroke = HitTester.strokeAt(pat, p.getX(), p.getY(), tol);
        if (stroke >= 0) {
            ctx.select(Selection.ofStroke(stroke));
            ctx.status("Stroke " + pat.strokes().get(stroke).order() + " on '" + pat.pieces().get(pat.strokes().get(stroke).piece()).name()
                    + "' (Delete removes it)");
            start = null;
            return;
        }
        int seam = HitTester.seamAt(pat, p.getX(), p.getY(), tol);
        if (seam >= 0) {
            ctx.select(Selection.ofSeam(seam));
            ctx.status(SewTool.describe(pat, pat.seams().get(seam)) + " (O reverses it, Delete removes it)");
            start = null;
            return;
        }
        int piece = HitTester.pieceAt(pat, p.getX(), p.getY());
        if (piece < 0) {
            if (!e.isShiftDown()) ctx.select(Selection.NONE);
            band = new Rectangle2D.Double(p.getX(), p.getY(), 0, 0);
            return;
        }
        Selection sel = ctx.selection();
        if (e.isShiftDown()) {
            ctx.select(sel.togglePiece(piece));
            if (!ctx.selection().hasPiece(piece)) {
                start = null;
                return;
            }
        } else if (!sel.hasPiece(piece) || sel.point() >= 0) {
            ctx.select(Selection.ofPiece(piece));
        }
        moving = true;
        // snap the outline point nearest the grab, so pieces can be put edge to edge
        HitTester.VertexHit v = HitTester.vertexAt(pat, p.getX(), p.getY(), ctx.metres(4 * HIT_PX), piece);
        double[] q = v != null ? layoutVertex(pat, v.piece(), v.vertex()) : new double[] {p.getX(), p.getY()};
        anchorX = q[0];
        anchorY = q[1];
        Piece pc = pat.pieces().get(piece);
        ctx.status(String.format("Selected %s: %.1f cm\u00b2, %s side up (drag to move, F2 renames)", describe(pat, ctx.selection().pieces()),
                pc.outline().area() * 1e4, pc.flipped() ? "back" : "front"));
    }

    @Override
    public void dragged(MouseEvent e, Point2D p) {
        if (start == null) return;
        if (band != null) {
            band.setFrameFromDiagonal(start, p);
            ctx.repaint();
            return;
        }
        if (!moving) return;
        Set<Integer> moved = new HashSet<>(ctx.selection().pieces());
        Snapper.Result s = snap(anchorX + p.getX() - start.x, anchorY + p.getY() - start.y, moved, -1, -1, new double[0]);
        double dx = s.x() - anchorX, dy = s.y() - anchorY;
        ctx.setPreview(translated(ctx.document().pattern(), ctx.selection().pieces(), dx, dy));
        ctx.status(String.format("Move %+.1f, %+.1f cm%s", dx * 100, dy * 100, s.kind() == Snapper.Kind.POINT ? "  (snapped to a point)" : ""));
        ctx.repaint();
    }

    @Override
    public void released(MouseEvent e, Point2D p) {
        if (start == null) return;
        if (band != null) {
            Pattern pat = ctx.document().pattern();
            List<Integer> inside = new ArrayList<>(e.isShiftDown() ? ctx.selection().pieces() : List.of());
            for (int i = 0; i < pat.pieces().size(); i++) {
                if (band.contains(HitTester.layoutPath(pat.pieces().get(i)).getBounds2D())) inside.add(i);
            }
            ctx.select(Selection.ofPieces(inside));
            ctx.status(inside.isEmpty() ? "Nothing selected" : "Selected " + describe(pat, ctx.selection().pieces()));
            band = null;
        } else if (moving && ctx.preview() != null) {
            commit(ctx.selection().pieces().size() == 1 ? "Move piece" : "Move pieces", ctx.preview());
        }
        start = null;
        moving = false;
        ctx.repaint();
    }

    @Override
    public void moved(MouseEvent e, Point2D p) {
        int h = HitTester.pieceAt(ctx.document().pattern(), p.getX(), p.getY());
        if (h != hover) {
            hover = h;
            ctx.repaint();
        }
    }

    @Override
    public boolean cancel() {
        if (start == null) return false;
        start = null;
        band = null;
        moving = false;
        ctx.setPreview(null);
        ctx.repaint();
        return true;
    }

    @Override
    public void paint(Graphics2D g, ViewTransform view) {
        Pattern pat = ctx.pattern();
        if (band == null && start == null && hover >= 0 && hover < pat.pieces().size() && !ctx.selection().hasPiece(hover)) {
            g.setColor(EditorStyle.alpha(EditorStyle.SELECTION, 130));
            g.setStroke(new BasicStroke(2f));
            g.draw(view.toScreen().createTransformedShape(HitTester.layoutPath(pat.pieces().get(hover))));
        }
        if (band == null) return;
        Rectangle2D r = view.toScreen().createTransformedShape(band).getBounds2D();
        g.setColor(EditorStyle.alpha(EditorStyle.SELECTION, 40));
        g.fill(r);
        g.setColor(EditorStyle.SELECTION);
        g.setStroke(new BasicStroke(1f));
        g.draw(r);
    }

    /**
     * @param p      a pattern
     * @param pieces piece indices
     * @param dx     layout offset x, metres
     * @param dy     layout offset y, metres
     * @return the pattern with those pieces moved
     */
    public static Pattern translated(Pattern p, List<Integer> pieces, double dx, double dy) {
        List<Piece> out = new ArrayList<>(p.pieces());
        for (int i : pieces) {
            Piece pc = out.get(i);
            out.set(i, pc.withLayout(pc.tx() + dx, pc.ty() + dy, pc.rotation()));
        }
        return p.withPieces(out);
    }

    static double[] layoutVertex(Pattern p, int piece, int vertex) {
        Piece pc = p.pieces().get(piece);
        Outline o = pc.outline();
        return pc.toLayout(o.vertexX(vertex), o.vertexY(vertex), new double[2]);
    }

    static String describe(Pattern p, List<Integer> pieces) {
        if (pieces.size() == 1) return "'" + p.pieces().get(pieces.get(0)).name() + "'";
        return pieces.size() + " pieces";
    }
}
