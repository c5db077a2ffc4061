package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Stroke2D;
import java.awt.Color;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Path2D;
import java.awt.geom.Point2D;

/**
 * The marks of a pattern stroke on screen: the disc with its number at the start, and the arrowhead
 * at the end (a stroke's direction matters for the correspondence). Their places are known before
 * anything is painted, so that the labels can keep clear of them ({@link #reserve}).
 *
 * @param startX screen x of the stroke's first point
 * @param startY screen y of its first point
 * @param endX   screen x of its last point
 * @param endY   screen y of its last point
 * @param angle  direction of the arrowhead, radians on screen
 */
record StrokeEnds(double startX, double startY, double endX, double endY, double angle) {
    /** Radius of the number's disc, pixels. */
    static final double DISC = 9;
    /** Length of the arrowhead, pixels. */
    static final double HEAD = 10;
    /** Room kept free around a mark, pixels. */
    private static final double MARGIN = 2;

    /**
     * @param view the view
     * @param p    the pattern
     * @param s    one of its strokes
     * @return the stroke's marks on screen
     */
    static StrokeEnds of(ViewTransform view, Pattern p, Stroke2D s) {
        Piece pc = p.pieces().get(s.piece());
        double[] q = new double[2];
        int n = s.pointCount();
        Point2D end = view.toScreen(pc.toLayout(s.x(n - 1), s.y(n - 1), q)[0], q[1], new Point2D.Double());
        // the arrowhead points along the last 8 pixels or more of the stroke
        int back = n - 1;
        Point2D prev = new Point2D.Double();
        do {
            back--;
            view.toScreen(pc.toLayout(s.x(back), s.y(back), q)[0], q[1], prev);
        } while (back > 0 && prev.distance(end) < 8);
        Point2D start = view.toScreen(pc.toLayout(s.x(0), s.y(0), q)[0], q[1], new Point2D.Double());
        return new StrokeEnds(start.getX(), start.getY(), end.getX(), end.getY(),
                Math.atan2(end.getY() - prev.getY(), end.getX() - prev.getX()));
    }

    /** @param labels the placer that the labels of this paint will go through: they keep clear of the marks */
    void reserve(LabelPlacer labels) {
        double r = DISC + MARGIN;
        labels.reserve(startX - r, startY - r, 2 * r, 2 * r);
        double h = HEAD + MARGIN;
        labels.reserve(endX - h, endY - h, 2 * h, 2 * h);
    }

    /**
     * Paints the arrowhead and the numbered disc.
     *
     * @param g        graphics in screen pixels
     * @param order    the stroke's number
     * @param selected whether the stroke is selected
     */
    void paint(Graphics2D g, int order, boolean selected) {
        g.setColor(selected ? EditorStyle.SELECTION : EditorStyle.STROKE);
        Path2D.Double head = new Path2D.Double();
        head.moveTo(endX, endY);
        head.lineTo(endX - HEAD * Math.cos(angle - 0.45), endY - HEAD * Math.sin(angle - 0.45));
        head.lineTo(endX - HEAD * Math.cos(angle + 0.45), endY - HEAD * Math.sin(angle + 0.45));
        head.closePath();
        g.fill(head);
        g.fill(new Ellipse2D.Double(startX - DISC, startY - DISC, 2 * DISC, 2 * DISC));
        g.setFont(EditorStyle.BOLD);
        String num = Integer.toString(order);
        FontMetrics fm = g.getFontMetrics();
        g.setColor(Color.WHITE);
        g.drawString(num, (float) (startX - fm.stringWidth(num) / 2.0), (float) (startY + fm.getAscent() / 2.0 - 1));
    }
}
