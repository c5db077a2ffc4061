package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.event.MouseEvent;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;
import java.util.Arrays;
import javax.swing.SwingUtilities;

/**
 * Draws a correspondence stroke freehand on a piece: press on the piece and drag. Points are kept
 * every few pixels while the cursor stays on the piece it started on; the stroke gets the next number
 * (1, 2, 3, ... in drawing order) and pairs with the body stroke of the same number.
 */
public final class StrokeTool extends PatternTool {
    /** Spacing of kept points, pixels. */
    public static final double SPACING_PX = 3;
    /** Shortest stroke kept, pixels. */
    public static final double MIN_LENGTH_PX = 12;

    private int piece = -1;
    private float[] points = new float[0];
    private int count;
    private double lastX, lastY, length;
    private final Path2D.Double layoutPath = new Path2D.Double();

    /** @param ctx the editor */
    public StrokeTool(EditorContext ctx) {
        super(ctx);
    }

    @Override
    public String label() {
        return "Stroke";
    }

    @Override
    public String tooltip() {
        return "<html><b>Correspondence stroke (K)</b><br>Drag on a piece to draw a stroke; strokes are numbered 1, 2, 3... in drawing order<br>(a new stroke takes the number of one deleted).<br>"
                + "Stroke <i>k</i> on the pattern pairs with stroke <i>k</i> on the body.<br>Select a stroke and press Delete to remove it, N to give it another number; Ctrl+R renumbers.</html>";
    }

    @Override
    public ToolIcons.Glyph glyph() {
        return ToolIcons.Glyph.STROKE;
    }

    @Override
    public char shortcut() {
        return 'K';
    }

    @Override
    public String hint() {
        return "Stroke: drag on a piece to draw correspondence stroke " + ctx.document().pattern().nextStrokeNumber();
    }

    @Override
    public void pressed(MouseEvent e, Point2D p) {
        if (!SwingUtilities.isLeftMouseButton(e)) return;
        Pattern pat = ctx.document().pattern();
        piece = HitTester.pieceAt(pat, p.getX(), p.getY());
        if (piece < 0) {
            ctx.refuse("Start a stroke on a piece");
            return;
        }
        count = 0;
        length = 0;
        points = new float[64];
        layoutPath.reset();
        layoutPath.moveTo(p.getX(), p.getY());
        add(pat.pieces().get(piece), p.getX(), p.getY());
        ctx.repaint();
    }

    @Override
    public void dragged(MouseEvent e, Point2D p) {
        if (piece < 0) return;
        Pattern pat = ctx.document().pattern();
        if (Math.hypot(p.getX() - lastX, p.getY() - lastY) < ctx.metres(SPACING_PX)) return;
        if (!HitTester.layoutPath(pat.pieces().get(piece)).contains(p.getX(), p.getY())) return;
        length += Math.hypot(p.getX() - lastX, p.getY() - lastY);
        layoutPath.lineTo(p.getX(), p.getY());
        add(pat.pieces().get(piece), p.getX(), p.getY());
        ctx.repaint();
    }

    private void add(Piece pc, double x, double y) {
        double[] l = pc.fromLayout(x, y, new double[2]);
        if (2 * count + 2 > points.length) points = Arrays.copyOf(points, points.length * 2);
        points[2 * count] = (float) l[0];
        points[2 * count + 1] = (float) l[1];
        count++;
        lastX = x;
        lastY = y;
    }

    @Override
    public void released(MouseEvent e, Point2D p) {
        if (piece < 0) return;
        int on = piece;
        piece = -1;
        if (count < 2 || length < ctx.metres(MIN_LENGTH_PX)) {
            ctx.refuse("Stroke too short: drag further across the piece");
            ctx.repaint();
            return;
        }
        finish(on, Arrays.copyOf(points, 2 * count));
    }

    /**
     * Adds a stroke with the next number.
     *
     * @param piece  piece index
     * @param xy     #P*2 packed points in the piece's frame
     * @return true when added
     */
    public boolean finish(int piece, float[] xy) {
        Pattern pat = ctx.document().pattern();
        int k = pat.nextStrokeNumber();
        if (!commit("Draw stroke " + k, pat.withStrokeAdded(piece, xy))) return false;
        ctx.select(Selection.ofStroke(ctx.document().pattern().strokes().size() - 1));
        ctx.status("Stroke " + k + " on '" + pat.pieces().get(piece).name() + "': it pairs with body stroke " + k + " (draw that in the 3D view if it is not there yet)");
        return true;
    }

    @Override
    public boolean cancel() {
        if (piece < 0) return false;
        piece = -1;
        ctx.repaint();
        return true;
    }

    @Override
    public void paint(Graphics2D g, ViewTransform view) {
        if (piece < 0 || count < 2) return;
        g.setColor(EditorStyle.STROKE);
        g.setStroke(new BasicStroke(2.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
        g.draw(view.toScreen().createTransformedShape(layoutPath));
    }
}
