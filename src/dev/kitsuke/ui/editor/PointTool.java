package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.OutlineValidator;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternEdits;
import dev.kitsuke.pattern.Piece;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import javax.swing.SwingUtilities;

/**
 * Edits outline points: drag a point to move it (it snaps to other points and the grid), drag a curve
 * handle to reshape the curve, double-click an edge to insert a point there, Alt+click a point (or
 * select it and press Delete) to remove it. A change that would make the outline cross itself or lose
 * its area is shown in the warning colour while dragging and refused on release: the piece stays as it
 * was.
 */
public final class PointTool extends PatternTool {
    private int piece = -1, vertex = -1, handleEdge = -1, bendEdge = -1;
    private double bendT, startX, startY;
    private boolean secondHandle;
    private boolean dragging;

    /** @param ctx the editor */
    public PointTool(EditorContext ctx) {
        super(ctx);
    }

    @Override
    public String label() {
        return "Points";
    }

    @Override
    public String tooltip() {
        return "<html><b>Edit points (A)</b><br>Drag an outline point or a curve handle to reshape the piece.<br>"
                + "Drag an edge of the selected piece to bend it into a curve.<br>"
                + "Double-click an edge to insert a point; Alt+click a point, or Delete, removes it.</html>";
    }

    @Override
    public ToolIcons.Glyph glyph() {
        return ToolIcons.Glyph.POINTS;
    }

    @Override
    public char shortcut() {
        return 'A';
    }

    @Override
    public String hint() {
        return "Edit points: drag points, handles or edges (to bend them), double-click an edge to add a point, Alt+click to remove one";
    }

    @Override
    public void pressed(MouseEvent e, Point2D p) {
        if (!SwingUtilities.isLeftMouseButton(e)) return;
        Pattern pat = ctx.document().pattern();
        double tol = hitTolerance();
        dragging = false;
        handleEdge = -1;
        bendEdge = -1;
        vertex = -1;
        Selection sel = ctx.selection();
        if (sel.pieces().size() == 1) {
            HitTester.HandleHit h = HitTester.handleAt(pat, sel.pieces().get(0), p.getX(), p.getY(), tol);
            if (h != null) {
                piece = h.piece();
                handleEdge = h.edge();
                secondHandle = h.second();
                dragging = true;
                return;
            }
        }
        int only = sel.pieces().size() == 1 ? sel.pieces().get(0) : -1;
        HitTester.VertexHit v = only >= 0 ? HitTester.vertexAt(pat, p.getX(), p.getY(), tol, only) : null;
        if (v == null) v = HitTester.vertexAt(pat, p.getX(), p.getY(), tol, -1);
        if (v != null) {
            if (e.isAltDown()) {
                removePoint(v.piece(), v.vertex());
                return;
            }
            piece = v.piece();
            vertex = v.vertex();
            dragging = true;
            ctx.select(Selection.ofPoint(piece, vertex));
            double[] q = SelectTool.layoutVertex(pat, piece, vertex);
            ctx.status(String.format("Point %d of '%s' at (%.1f, %.1f) cm", vertex + 1, pat.pieces().get(piece).name(), q[0] * 100, q[1] * 100));
            return;
        }
        HitTester.EdgeHit eh = HitTester.edgeAt(pat, p.getX(), p.getY(), tol);
        if (eh != null && e.getClickCount() >= 2) {
            insertPoint(eh.piece(), eh.edge(), eh.t());
            return;
        }
        if (eh != null && sel.pieces().size() == 1 && eh.piece() == sel.pieces().get(0)) {
            // dragging the middle part of an edge of the selected piece bends it
            piece = eh.piece();
            bendEdge = eh.edge();
            bendT = Math.max(0.1, Math.min(0.9, eh.t()));
            startX = p.getX();
            startY = p.getY();
            dragging = true;
            return;
        }
        int hit = eh != null ? eh.piece() : HitTester.pieceAt(pat, p.getX(), p.getY());
        ctx.select(hit >= 0 ? Selection.ofPiece(hit) : Selection.NONE);
        if (hit >= 0) ctx.status("Editing the points of '" + pat.pieces().get(hit).name() + "'");
    }

    @Override
    public void dragged(MouseEvent e, Point2D p) {
        if (!dragging) return;
        Pattern pat = ctx.document().pattern();
        Piece pc = pat.pieces().get(piece);
        Outline o;
        if (bendEdge >= 0) {
            o = bent(pc, bendEdge, bendT, p.getX() - startX, p.getY() - startY);
        } else if (handleEdge >= 0) {
            double[] l = pc.fromLayout(p.getX(), p.getY(), new double[2]);
            Edge ed = pc.outline().edge(handleEdge);
            Edge moved = secondHandle
                    ? Edge.cubic(ed.x0(), ed.y0(), ed.c1x(), ed.c1y(), l[0], l[1], ed.x1(), ed.y1())
                    : Edge.cubic(ed.x0(), ed.y0(), l[0], l[1], ed.c2x(), ed.c2y(), ed.x1(), ed.y1());
            List<Edge> edges = new ArrayList<>(pc.outline().edges());
            edges.set(handleEdge, moved);
            o = new Outline(edges);
        } else {
            Snapper.Result s = snap(p.getX(), p.getY(), Set.of(), piece, vertex, new double[0]);
            double[] l = pc.fromLayout(s.x(), s.y(), new double[2]);
            o = pc.outline().withVertex(vertex, l[0], l[1]);
        }
        ctx.setPreview(pat.withPiece(piece, pc.withOutline(o)));
        Optional<OutlineValidator.Problem> why = OutlineValidator.find(o);
        if (why.isPresent()) ctx.refuse("Invalid shape: " + PatternDocument.inCm(pc, why.get()) + " (releasing here keeps the piece as it was)");
        else ctx.status(String.format("Area %.1f cm\u00b2, outline %.1f cm", o.area() * 1e4, o.perimeter() * 100));
        ctx.repaint();
    }

    @Override
    public void released(MouseEvent e, Point2D p) {
        if (dragging && ctx.preview() != null) {
            commit(bendEdge >= 0 ? "Bend edge" : handleEdge >= 0 ? "Move curve handle" : "Move point", ctx.preview());
        }
        dragging = false;
        handleEdge = -1;
        bendEdge = -1;
    }

    @Override
    public boolean cancel() {
        if (!dragging) return false;
        dragging = false;
        ctx.setPreview(null);
        ctx.repaint();
        return true;
    }

    /**
     * Bends an edge so that its point at parameter t follows a layout displacement: both control points
     * move by d / (3 t (1 - t)), the amount that moves the curve point at t by d (a straight edge becomes a
     * cubic first).
     *
     * @param pc   the piece
     * @param edge edge index
     * @param t    curve parameter of the grabbed point, in (0, 1)
     * @param dx   layout displacement x, metres
     * @param dy   layout displacement y, metres
     * @return the piece's outline with the edge bent
     */
    public static Outline bent(Piece pc, int edge, double t, double dx, double dy) {
        double c = Math.cos(pc.rotation()), s = Math.sin(pc.rotation());
        double k = 1 / (3 * t * (1 - t));
        double lx = (c * dx + s * dy) * k, ly = (-s * dx + c * dy) * k;
        Edge e = pc.outline().edge(edge);
        // a straight edge as a cubic with its control points at the thirds keeps its parameter uniform,
        // so the grabbed point is the one that follows the cursor
        double c1x = e.isCubic() ? e.c1x() : e.x0() + (e.x1() - e.x0()) / 3, c1y = e.isCubic() ? e.c1y() : e.y0() + (e.y1() - e.y0()) / 3;
        double c2x = e.isCubic() ? e.c2x() : e.x0() + 2 * (e.x1() - e.x0()) / 3, c2y = e.isCubic() ? e.c2y() : e.y0() + 2 * (e.y1() - e.y0()) / 3;
        List<Edge> edges = new ArrayList<>(pc.outline().edges());
        edges.set(edge, Edge.cubic(e.x0(), e.y0(), c1x + lx, c1y + ly, c2x + lx, c2y + ly, e.x1(), e.y1()));
        return new Outline(edges);
    }

    /**
     * Inserts an outline point (the edge is split in two of the same shape; seams on it follow).
     *
     * @param piece piece index
     * @param edge  edge index
     * @param t     curve parameter in (0, 1)
     * @return true when inserted
     */
    public boolean insertPoint(int piece, int edge, double t) {
        if (t <= 1e-3 || t >= 1 - 1e-3) {
            ctx.refuse("Too close to an existing point");
            return false;
        }
        if (!commit("Insert point", PatternEdits.insertVertex(ctx.document().pattern(), piece, edge, t))) return false;
        ctx.select(Selection.ofPoint(piece, edge + 1));
        ctx.status("Inserted point " + (edge + 2) + " of '" + ctx.document().pattern().pieces().get(piece).name() + "'");
        return true;
    }

    /**
     * Removes an outline point; refused when the outline would have fewer than three points or become invalid.
     *
     * @param piece  piece index
     * @param vertex vertex index
     * @return true when removed
     */
    public boolean removePoint(int piece, int vertex) {
        return EditCommands.removePoint(ctx, piece, vertex);
    }

    @Override
    public void paint(java.awt.Graphics2D g, ViewTransform view) {
        Pattern pat = ctx.pattern();
        Selection sel = ctx.selection();
        if (sel.pieces().size() != 1 || sel.pieces().get(0) >= pat.pieces().size()) return;
        int i = sel.pieces().get(0);
        Piece pc = pat.pieces().get(i);
        double[] a = new double[2], b = new double[2];
        for (int e = 0; e < pc.outline().size(); e++) {
            Edge ed = pc.outline().edge(e);
            if (!ed.isCubic()) continue;
            pc.toLayout(ed.x0(), ed.y0(), a);
            pc.toLayout(ed.c1x(), ed.c1y(), b);
            EditorStyle.paintHandle(g, view, a[0], a[1], b[0], b[1]);
            pc.toLayout(ed.x1(), ed.y1(), a);
            pc.toLayout(ed.c2x(), ed.c2y(), b);
            EditorStyle.paintHandle(g, view, a[0], a[1], b[0], b[1]);
        }
        for (int v = 0; v < pc.outline().size(); v++) {
            pc.toLayout(pc.outline().vertexX(v), pc.outline().vertexY(v), a);
            EditorStyle.paintPoint(g, view, a[0], a[1], v == sel.point());
        }
    }
}
