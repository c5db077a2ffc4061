package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternEdits;
import java.awt.Graphics2D;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import javax.swing.SwingUtilities;

/**
 * Scales a piece uniformly about the centre of its bounding box: press on a piece and drag away from
 * the centre to enlarge, toward it to shrink; Shift snaps to 5% steps. The piece's strokes scale with it.
 */
public final class ScaleTool extends PatternTool {
    private static final double MIN_FACTOR = 0.05;
    private int piece = -1;
    private double cx, cy, r0;

    /** @param ctx the editor */
    public ScaleTool(EditorContext ctx) {
        super(ctx);
    }

    @Override
    public String label() {
        return "Scale";
    }

    @Override
    public String tooltip() {
        return "<html><b>Scale (S)</b><br>Drag a piece away from its centre to enlarge it, toward it to shrink it.<br>"
                + "Shift snaps to 5% steps; strokes on the piece scale with it.</html>";
    }

    @Override
    public ToolIcons.Glyph glyph() {
        return ToolIcons.Glyph.SCALE;
    }

    @Override
    public char shortcut() {
        return 'S';
    }

    @Override
    public String hint() {
        return "Scale: drag a piece away from or toward its centre (Shift: 5% steps)";
    }

    @Override
    public void pressed(MouseEvent e, Point2D p) {
        if (!SwingUtilities.isLeftMouseButton(e)) return;
        Pattern pat = ctx.document().pattern();
        piece = TransformPivot.pick(ctx, p);
        if (piece < 0) return;
        double[] c = TransformPivot.centre(pat.pieces().get(piece));
        cx = c[0];
        cy = c[1];
        r0 = Math.max(ctx.metres(10), Math.hypot(p.getX() - cx, p.getY() - cy));
    }

    @Override
    public void dragged(MouseEvent e, Point2D p) {
        if (piece < 0) return;
        double f = Math.max(MIN_FACTOR, Math.hypot(p.getX() - cx, p.getY() - cy) / r0);
        if (e.isShiftDown()) f = Math.max(MIN_FACTOR, Math.rint(f * 20) / 20);
        ctx.setPreview(PatternEdits.scale(ctx.document().pattern(), piece, f));
        ctx.status(String.format("Scale %.0f%%", f * 100));
        ctx.repaint();
    }

    @Override
    public void released(MouseEvent e, Point2D p) {
        if (piece < 0) return;
        if (ctx.preview() != null) commit("Scale piece", ctx.preview());
        piece = -1;
    }

    @Override
    public boolean cancel() {
        if (piece < 0) return false;
        piece = -1;
        ctx.setPreview(null);
        ctx.repaint();
        return true;
    }

    @Override
    public void paint(Graphics2D g, ViewTransform view) {
        TransformPivot.paint(g, view, ctx, piece);
    }
}
