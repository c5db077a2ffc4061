package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.OutlineValidator;
import dev.kitsuke.pattern.Piece;
import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import javax.swing.SwingUtilities;

/**
 * Draws a new piece like a pen tool: each click adds an outline point; dragging while the button is
 * down pulls that point's curve handles (symmetric, as in common vector editors); clicking the first
 * point again, double-clicking or Enter closes the outline. Backspace removes the last point, Escape
 * abandons the piece. A closed outline that crosses itself or has no area is refused and stays open
 * for correction. The new piece runs counter-clockwise, its frame centred on its bounding box.
 */
public final class DrawPieceTool extends PatternTool {
    /** One point being drawn, layout metres; the handles are null for a corner. */
    private static final class Node {
        final double x, y;
        double[] in, out;

        Node(double x, double y) {
            this.x = x;
            this.y = y;
        }
    }

    private final List<Node> nodes = new ArrayList<>();
    private boolean pulling;
    private final Point2D.Double cursor = new Point2D.Double(Double.NaN, Double.NaN);
    private Snapper.Kind cursorSnap = Snapper.Kind.NONE;

    /** @param ctx the editor */
    public DrawPieceTool(EditorContext ctx) {
        super(ctx);
    }

    @Override
    public String label() {
        return "Piece";
    }

    @Override
    public String tooltip() {
        return "<html><b>Draw piece (P)</b><br>Click to add outline points; drag to pull curve handles.<br>"
                + "Click the first point, double-click or press Enter to close.<br>Backspace removes the last point, Escape cancels.</html>";
    }

    @Override
    public ToolIcons.Glyph glyph() {
        return ToolIcons.Glyph.PIECE;
    }

    @Override
    public char shortcut() {
        return 'P';
    }

    @Override
    public String hint() {
        return "Draw piece: click to add points, drag for curves, click the first point or press Enter to close";
    }

    /** @return the number of points placed so far */
    public int pointCount() {
        return nodes.size();
    }

    @Override
    public void pressed(MouseEvent e, Point2D p) {
        if (!SwingUtilities.isLeftMouseButton(e)) return;
        if (e.getClickCount() >= 2 && nodes.size() >= 3) {
            finish();
            return;
        }
        if (nodes.size() >= 3) {
            Node first = nodes.get(0);
            if (Math.hypot(p.getX() - first.x, p.getY() - first.y) <= hitTolerance()) {
                finish();
                return;
            }
        }
        Snapper.Result s = snap(p.getX(), p.getY(), Set.of(), -1, -1, drawnPoints());
        if (!nodes.isEmpty()) {
            Node last = nodes.get(nodes.size() - 1);
            if (Math.hypot(s.x() - last.x, s.y() - last.y) < 1e-9) return;
        }
        nodes.add(new Node(s.x(), s.y()));
        pulling = true;
        ctx.status(nodes.size() + (nodes.size() == 1 ? " point" : " points") + "; click the first point or press Enter to close");
        ctx.repaint();
    }

    @Override
    public void dragged(MouseEvent e, Point2D p) {
        cursor.setLocation(p);
        if (!pulling || nodes.isEmpty()) return;
        Node n = nodes.get(nodes.size() - 1);
        if (Math.hypot(p.getX() - n.x, p.getY() - n.y) < ctx.metres(3)) {
            n.in = null;
            n.out = null;
        } else {
            n.out = new double[] {p.getX(), p.getY()};
            n.in = new double[] {2 * n.x - p.getX(), 2 * n.y - p.getY()};
        }
        ctx.repaint();
    }

    @Override
    public void released(MouseEvent e, Point2D p) {
        pulling = false;
    }

    @Override
    public void moved(MouseEvent e, Point2D p) {
        Snapper.Result s = snap(p.getX(), p.getY(), Set.of(), -1, -1, drawnPoints());
        cursor.setLocation(s.x(), s.y());
        cursorSnap = s.kind();
        ctx.repaint();
    }

    @Override
    public boolean keyPressed(int keyCode) {
        if (keyCode == KeyEvent.VK_ENTER && !nodes.isEmpty()) {
            finish();
            return true;
        }
        if (keyCode == KeyEvent.VK_BACK_SPACE && !nodes.isEmpty()) {
            nodes.remove(nodes.size() - 1);
            ctx.repaint();
            return true;
        }
        return false;
    }

    @Override
    public boolean cancel() {
        if (nodes.isEmpty()) return false;
        nodes.clear();
        pulling = false;
        ctx.status("Piece abandoned");
        ctx.repaint();
        return true;
    }

    /**
     * Closes the outline and adds the piece, or refuses it with a message (the points stay for correction).
     *
     * @return true when a piece was added
     */
    public boolean finish() {
        pulling = false;
        if (nodes.size() < 3) {
            ctx.refuse("A piece needs at least 3 points");
            return false;
        }
        double[] box = {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
        for (Node n : nodes) {
            box[0] = Math.min(box[0], n.x);
            box[1] = Math.min(box[1], n.y);
            box[2] = Math.max(box[2], n.x);
            box[3] = Math.max(box[3], n.y);
        }
        double cx = 0.5 * (box[0] + box[2]), cy = 0.5 * (box[1] + box[3]);
        List<Edge> edges = new ArrayList<>();
        for (int i = 0; i < nodes.size(); i++) {
            Node a = nodes.get(i), b = nodes.get((i + 1) % nodes.size());
            if (a.out == null && b.in == null) {
                edges.add(Edge.line(a.x - cx, a.y - cy, b.x - cx, b.y - cy));
            } else {
                double[] c1 = a.out != null ? a.out : new double[] {a.x, a.y};
                double[] c2 = b.in != null ? b.in : new double[] {b.x, b.y};
                edges.add(Edge.cubic(a.x - cx, a.y - cy, c1[0] - cx, c1[1] - cy, c2[0] - cx, c2[1] - cy, b.x - cx, b.y - cy));
            }
        }
        Outline o = new Outline(edges);
        Optional<OutlineValidator.Problem> why = OutlineValidator.find(o);
        var p = ctx.document().pattern();
        int k = p.pieces().size() + 1;
        while (p.indexOf("piece " + k) >= 0) k++;
        Piece piece = new Piece("piece " + k, o).withLayout(cx, cy, 0);
        if (why.isPresent()) {
            // the cause first: the hint after it may be cut off (the whole line is the tooltip)
            ctx.refuse("Piece refused: " + PatternDocument.inCm(piece, why.get()).replaceFirst("^outline ", "") + "; move or remove points (Backspace)");
            return false;
        }
        if (!o.isCounterClockwise()) {
            o = o.reversed();
            piece = piece.withOutline(o);
        }
        if (!commit("Draw piece", p.withPieceAdded(piece))) return false;
        nodes.clear();
        int index = ctx.document().pattern().pieces().size() - 1;
        ctx.select(Selection.ofPiece(index));
        ctx.status(String.format("Added '%s': %.1f cm\u00b2 area, %.1f cm outline", piece.name(), o.area() * 1e4, o.perimeter() * 100));
        return true;
    }

    private double[] drawnPoints() {
        double[] xy = new double[2 * nodes.size()];
        for (int i = 0; i < nodes.size(); i++) {
            xy[2 * i] = nodes.get(i).x;
            xy[2 * i + 1] = nodes.get(i).y;
        }
        return xy;
    }

    @Override
    public void paint(Graphics2D g, ViewTransform view) {
        if (!Double.isNaN(cursor.x) && cursorSnap == Snapper.Kind.POINT && !pulling) {
            // a ring where the next point would snap onto an existing one
            Point2D c = view.toScreen(cursor.x, cursor.y, new Point2D.Double());
            g.setColor(EditorStyle.DRAWING);
            g.setStroke(new BasicStroke(1.5f));
            g.draw(new java.awt.geom.Ellipse2D.Double(c.getX() - 7, c.getY() - 7, 14, 14));
        }
        if (nodes.isEmpty()) return;
        Path2D.Double path = new Path2D.Double();
        path.moveTo(nodes.get(0).x, nodes.get(0).y);
        for (int i = 1; i < nodes.size(); i++) curve(path, nodes.get(i - 1), nodes.get(i));
        Path2D screen = new Path2D.Double(path, view.toScreen());
        g.setColor(EditorStyle.DRAWING);
        g.setStroke(new BasicStroke(1.5f));
        g.draw(screen);
        if (!Double.isNaN(cursor.x) && !pulling) {
            Point2D a = view.toScreen(nodes.get(nodes.size() - 1).x, nodes.get(nodes.size() - 1).y, new Point2D.Double());
            Point2D b = view.toScreen(cursor.x, cursor.y, new Point2D.Double());
            g.setStroke(EditorStyle.DASHED);
            g.draw(new java.awt.geom.Line2D.Double(a, b));
        }
        for (int i = 0; i < nodes.size(); i++) {
            Node n = nodes.get(i);
            if (n.in != null) EditorStyle.paintHandle(g, view, n.x, n.y, n.in[0], n.in[1]);
            if (n.out != null) EditorStyle.paintHandle(g, view, n.x, n.y, n.out[0], n.out[1]);
            EditorStyle.paintPoint(g, view, n.x, n.y, i == 0 && nodes.size() >= 3);
        }
    }

    private static void curve(Path2D path, Node a, Node b) {
        if (a.out == null && b.in == null) {
            path.lineTo(b.x, b.y);
        } else {
            double[] c1 = a.out != null ? a.out : new double[] {a.x, a.y};
            double[] c2 = b.in != null ? b.in : new double[] {b.x, b.y};
            path.curveTo(c1[0], c1[1], c2[0], c2[1], b.x, b.y);
        }
    }
}
