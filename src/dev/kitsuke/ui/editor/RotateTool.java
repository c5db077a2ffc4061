package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternEdits;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;

/**
 * Rotates a piece about the centre of its bounding box: press on a piece and drag around the centre;
 * Shift snaps to 15 degree steps.
 */
public final class RotateTool extends PivotTool {
    private static final double STEP = Math.toRadians(15);
    private double angle0;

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
    protected void begin(Point2D p) {
        angle0 = Math.atan2(p.getY() - cy, p.getX() - cx);
    }

    @Override
    protected Pattern transformed(MouseEvent e, Point2D p) {
        double a = Math.IEEEremainder(Math.atan2(p.getY() - cy, p.getX() - cx) - angle0, 2 * Math.PI);
        if (e.isShiftDown()) a = Math.rint(a / STEP) * STEP;
        ctx.status(String.format("Rotate %+.1f\u00b0", Math.toDegrees(a)));
        return PatternEdits.rotate(ctx.document().pattern(), piece, a, cx, cy);
    }

    @Override
    protected String editName() {
        return "Rotate piece";
    }
}
