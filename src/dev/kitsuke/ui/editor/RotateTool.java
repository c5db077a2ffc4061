package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternEdits;
import java.awt.Graphics2D;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import javax.swing.SwingUtilities;

/**
 * Rotates a piece about the centre of its bounding box: press on a piece and drag around the centre;
 * Shift snaps to 15 degree steps.
 */
public final class RotateTool extends PatternTool {
    private static final double STEP = Math.toRadians(15);
    private int piece = -1;
    private double cx, cy, angle0, angle;

    /** @param ctx the editor */
    public RotateTool(EditorContext ctx) {
        super(ctx);
    }

    @Override
    public String label() {
        return "Rotate";
    }

    @Override
    public String tooltip() {
        return "<html><b>Rotate (R)</b><br>Drag a piece around its centre to rotate it; Shift snaps to 15\u00b0.</html>";
    }

    @Override
    public ToolIcons.Glyph glyph() {
        return ToolIcons.Glyph.ROTATE;
    }

    @Override
    public char shortcut() {
        return 'R';
    }

    @Override
    public String hint() {
        return "Rotate: drag a piece around its centre (Shift: 15\u00b0 steps)";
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
        angle0 = Math.atan2(p.getY() - cy, p.getX() - cx);
        angle = 0;
    }

    @Override
    public void dragged(MouseEvent e, Point2D p) {
        if (piece < 0) return;
        double a = Math.IEEEremainder(Math.atan2(p.getY() - cy, p.getX() - cx) - angle0, 2 * Math.PI);
        if (e.isShiftDown()) a = Math.rint(a / STEP) * STEP;
        angle = a;
        ctx.setPreview(PatternEdits.rotate(ctx.document().pattern(), piece, angle, cx, cy));
        ctx.status(String.format("Rotate %+.1f\u00b0", Math.toDegrees(angle)));
        ctx.repaint();
    }

    @Override
    public void released(MouseEvent e, Point2D p) {
        if (piece < 0) return;
        if (ctx.preview() != null) commit("Rotate piece", ctx.preview());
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
