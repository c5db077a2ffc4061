package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternEdits;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;

/**
 * Scales a piece uniformly about the centre of its bounding box: press on a piece and drag away from
 * the centre to enlarge, toward it to shrink; Shift snaps to 5% steps. The piece's strokes scale with it.
 */
public final class ScaleTool extends PivotTool {
    private static final double MIN_FACTOR = 0.05;
    private double r0;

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
    protected void begin(Point2D p) {
        r0 = Math.max(ctx.metres(10), Math.hypot(p.getX() - cx, p.getY() - cy));
    }

    @Override
    protected Pattern transformed(MouseEvent e, Point2D p) {
        double f = Math.max(MIN_FACTOR, Math.hypot(p.getX() - cx, p.getY() - cy) / r0);
        if (e.isShiftDown()) f = Math.max(MIN_FACTOR, Math.rint(f * 20) / 20);
        ctx.status(String.format("Scale %.0f%%", f * 100));
        return PatternEdits.scale(ctx.document().pattern(), piece, f);
    }

    @Override
    protected String editName() {
        return "Scale piece";
    }
}
