package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternEdits;
import dev.kitsuke.pattern.Piece;
import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.geom.Line2D;
import java.awt.geom.Point2D;

/** The piece and pivot that the rotate and scale tools work on: the centre of the piece's bounding box. */
final class TransformPivot {
    private TransformPivot() {
    }

    /** Picks the piece under the cursor (selecting it), else the single selected piece; -1 when none. */
    static int pick(EditorContext ctx, Point2D p) {
        Pattern pat = ctx.document().pattern();
        int hit = HitTester.pieceAt(pat, p.getX(), p.getY());
        if (hit >= 0) {
            if (!ctx.selection().hasPiece(hit) || ctx.selection().pieces().size() != 1) ctx.select(Selection.ofPiece(hit));
            return hit;
        }
        if (ctx.selection().pieces().size() == 1) return ctx.selection().pieces().get(0);
        ctx.status("Press on a piece");
        return -1;
    }

    /** The layout point of the centre of the piece's bounding box (in its own frame). */
    static double[] centre(Piece pc) {
        double[] b = PatternEdits.bounds(pc.outline());
        return pc.toLayout(0.5 * (b[0] + b[2]), 0.5 * (b[1] + b[3]), new double[2]);
    }

    /** Draws a cross at the pivot of the selected (or active) piece. */
    static void paint(Graphics2D g, ViewTransform view, EditorContext ctx, int active) {
        Pattern pat = ctx.pattern();
        int i = active >= 0 ? active : ctx.selection().pieces().size() == 1 ? ctx.selection().pieces().get(0) : -1;
        if (i < 0 || i >= pat.pieces().size()) return;
        double[] c = centre(pat.pieces().get(i));
        Point2D s = view.toScreen(c[0], c[1], new Point2D.Double());
        g.setColor(EditorStyle.SELECTION);
        g.setStroke(new BasicStroke(1.5f));
        g.draw(new Line2D.Double(s.getX() - 7, s.getY(), s.getX() + 7, s.getY()));
        g.draw(new Line2D.Double(s.getX(), s.getY() - 7, s.getX(), s.getY() + 7));
    }
}
