package dev.kitsuke.ui.editor;

import dev.kitsuke.render.Palette;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.Stroke;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.awt.geom.RoundRectangle2D;

/** Colours, strokes and small drawing helpers of the pattern editor (on the canvas's dark grid). */
public final class EditorStyle {
    /** Fill of a piece whose front side faces the viewer (the 3D view's cloth front colour). */
    public static final Color FRONT = new Color(Palette.CLOTH_FRONT);
    /** Fill of a flipped piece, showing its back (the 3D view's cloth back colour). */
    public static final Color BACK = new Color(Palette.CLOTH_BACK);
    /** Outline of a piece. */
    public static final Color OUTLINE = new Color(0xE8ECF1);
    /** Selected pieces, points, seams and strokes. */
    public static final Color SELECTION = new Color(0x4DD0E1);
    /** Seams whose two sides have the same length. */
    public static final Color SEAM = new Color(0x9CCC65);
    /** Seams whose two sides differ by more than 1%, and refused shapes. */
    public static final Color WARNING = new Color(0xFF7043);
    /** Correspondence strokes. */
    public static final Color STROKE = new Color(0xE040FB);
    /** Outline being drawn. */
    public static final Color DRAWING = new Color(0xFFEE58);
    /** Mesh wireframe lines. */
    public static final Color WIRE = new Color(20, 24, 30, 150);
    /** Text labels. */
    public static final Color LABEL = new Color(0xF5F7FA);
    /** Label backgrounds. */
    public static final Color LABEL_BACK = new Color(24, 26, 30, 200);
    /** Dashed feedback lines. */
    public static final Stroke DASHED = new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, new float[] {5f, 4f}, 0f);
    /** Label font. */
    public static final Font FONT = new Font(Font.SANS_SERIF, Font.PLAIN, 11);
    /** Bold label font. */
    public static final Font BOLD = new Font(Font.SANS_SERIF, Font.BOLD, 11);

    private static final double POINT_PX = 3.5;

    private EditorStyle() {
    }

    /**
     * Draws an outline point as a small square.
     *
     * @param g         graphics in screen pixels
     * @param view      the view
     * @param x         layout x
     * @param y         layout y
     * @param highlight true to draw it larger and filled (the point that closes, or the selected one)
     */
    public static void paintPoint(Graphics2D g, ViewTransform view, double x, double y, boolean highlight) {
        Point2D s = view.toScreen(x, y, new Point2D.Double());
        double r = highlight ? POINT_PX + 1.5 : POINT_PX;
        Rectangle2D box = new Rectangle2D.Double(s.getX() - r, s.getY() - r, 2 * r, 2 * r);
        g.setColor(highlight ? SELECTION : Color.WHITE);
        g.fill(box);
        g.setColor(new Color(0x202327));
        g.setStroke(new BasicStroke(1f));
        g.draw(box);
    }

    /**
     * Draws a curve handle: a thin line from its point to a small disc.
     *
     * @param g    graphics in screen pixels
     * @param view the view
     * @param px   the outline point, layout x
     * @param py   the outline point, layout y
     * @param hx   the control point, layout x
     * @param hy   the control point, layout y
     */
    public static void paintHandle(Graphics2D g, ViewTransform view, double px, double py, double hx, double hy) {
        Point2D a = view.toScreen(px, py, new Point2D.Double());
        Point2D b = view.toScreen(hx, hy, new Point2D.Double());
        g.setColor(SELECTION);
        g.setStroke(new BasicStroke(1f));
        g.draw(new Line2D.Double(a, b));
        g.fill(new Ellipse2D.Double(b.getX() - 3.5, b.getY() - 3.5, 7, 7));
    }

    /**
     * Draws a text label centred on a screen point, on a rounded dark background.
     *
     * @param g    graphics in screen pixels
     * @param text the text
     * @param sx   screen x of the centre
     * @param sy   screen y of the centre
     * @param fg   text colour
     * @param font the font
     */
    public static void paintLabel(Graphics2D g, String text, double sx, double sy, Color fg, Font font) {
        g.setFont(font);
        FontMetrics fm = g.getFontMetrics();
        double w = fm.stringWidth(text) + 8, h = fm.getAscent() + fm.getDescent() + 3;
        g.setColor(LABEL_BACK);
        g.fill(new RoundRectangle2D.Double(sx - w / 2, sy - h / 2, w, h, 6, 6));
        g.setColor(fg);
        g.drawString(text, (float) (sx - w / 2 + 4), (float) (sy - h / 2 + 1.5 + fm.getAscent()));
    }

    /**
     * @param c     a colour
     * @param alpha 0..255
     * @return the colour with that alpha
     */
    public static Color alpha(Color c, int alpha) {
        return new Color(c.getRed(), c.getGreen(), c.getBlue(), alpha);
    }
}
