package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import java.awt.Graphics2D;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import javax.swing.SwingUtilities;

/**
 * A gesture that transforms one piece about the centre of its bounding box ({@link TransformPivot}):
 * press on a piece, drag to preview, release to commit one undoable edit, Escape to cancel.
 * Subclasses say what a drag does.
 */
abstract class PivotTool extends PatternTool {
    /** The piece being transformed, or -1. */
    protected int piece = -1;
    /** The pivot, pattern coordinates. */
    protected double cx, cy;

    /** @param ctx the editor */
    PivotTool(EditorContext ctx) {
        super(ctx);
    }

    /**
     * The gesture starts at p on {@link #piece}, whose pivot is {@link #cx}, {@link #cy}.
     *
     * @param p the press, pattern coordinates
     */
    protected abstract void begin(Point2D p);

    /**
     * @param e the drag event (for Shift)
     * @param p the cursor, pattern coordinates
     * @return the pattern with the piece transformed as the drag says; the status line is set too
     */
    protected abstract Pattern transformed(MouseEvent e, Point2D p);

    /** @return the name of the committed edit, for the Undo menu */
    protected abstract String editName();

    @Override
    public final void pressed(MouseEvent e, Point2D p) {
        if (!SwingUtilities.isLeftMouseButton(e)) return;
        piece = TransformPivot.pick(ctx, p);
        if (piece < 0) return;
        double[] c = TransformPivot.centre(ctx.document().pattern().pieces().get(piece));
        cx = c[0];
        cy = c[1];
        begin(p);
    }

    @Override
    public final void dragged(MouseEvent e, Point2D p) {
        if (piece < 0) return;
        ctx.setPreview(transformed(e, p));
        ctx.repaint();
    }

    @Override
    public final void released(MouseEvent e, Point2D p) {
        if (piece < 0) return;
        if (ctx.preview() != null) commit(editName(), ctx.preview());
        piece = -1;
    }

    @Override
    public final boolean cancel() {
        if (piece < 0) return false;
        piece = -1;
        ctx.setPreview(null);
        ctx.repaint();
        return true;
    }

    @Override
    public final void paint(Graphics2D g, ViewTransform view) {
        TransformPivot.paint(g, view, ctx, piece);
    }
}
