package dev.kitsuke.ui.editor;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Component;
import java.awt.Font;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.geom.Arc2D;
import java.awt.geom.Ellipse2D;
import java.awt.geom.Line2D;
import java.awt.geom.Path2D;
import java.awt.geom.Rectangle2D;
import javax.swing.Icon;
import javax.swing.UIManager;

/**
 * The editor's tool-bar icons, drawn as vector glyphs (crisp at any screen scale) in the look and
 * feel's foreground colour, dimmed when the button is disabled.
 */
public final class ToolIcons implements Icon {
    /** The glyphs. */
    public enum Glyph {
        /** select and move: an arrow cursor */
        SELECT,
        /** edit points: a curve with nodes and a handle */
        POINTS,
        /** draw a piece: a pen nib */
        PIECE,
        /** rotate: a circular arrow */
        ROTATE,
        /** scale: a small and a large square with a diagonal arrow */
        SCALE,
        /** sew: two edges joined by stitches */
        SEW,
        /** stroke: a numbered squiggle */
        STROKE,
        /** duplicate: two overlapping sheets */
        DUPLICATE,
        /** mirror: two triangles about a dashed axis */
        MIRROR,
        /** flip: a sheet showing both side colours */
        FLIP,
        /** delete: a bin */
        DELETE,
        /** renumber: 1 2 3 */
        RENUMBER,
        /** undo: an arrow turning back */
        UNDO,
        /** redo: an arrow turning forward */
        REDO,
        /** snap: a magnet */
        SNAP,
        /** wireframe: a triangle mesh */
        MESH
    }

    private static final int SIZE = 18;
    private final Glyph glyph;

    /** @param glyph what to draw */
    public ToolIcons(Glyph glyph) {
        this.glyph = glyph;
    }

    @Override
    public int getIconWidth() {
        return SIZE;
    }

    @Override
    public int getIconHeight() {
        return SIZE;
    }

    @Override
    public void paintIcon(Component c, Graphics g0, int x, int y) {
        Graphics2D g = (Graphics2D) g0.create();
        try {
            g.translate(x, y);
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
            Color fg = UIManager.getColor("Button.foreground");
            if (fg == null) fg = new Color(0xDDDDDD);
            if (c != null && !c.isEnabled()) fg = EditorStyle.alpha(fg, 90);
            g.setColor(fg);
            g.setStroke(new BasicStroke(1.5f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
            draw(g, fg);
        } finally {
            g.dispose();
        }
    }

    private void draw(Graphics2D g, Color fg) {
        switch (glyph) {
            case SELECT -> {
                Path2D p = poly(4, 2, 4, 15, 7.5, 11.5, 10, 16.5, 12, 15.5, 9.5, 10.5, 14, 10.5);
                g.fill(p);
            }
            case POINTS -> {
                Path2D p = new Path2D.Double();
                p.moveTo(2.5, 15);
                p.curveTo(4, 5, 12, 3, 15.5, 4);
                g.draw(p);
                g.draw(new Line2D.Double(9, 7.5, 15, 12));
                square(g, 2.5, 15);
                square(g, 15.5, 4);
                g.fill(new Ellipse2D.Double(13.2, 10.2, 3.6, 3.6));
            }
            case PIECE -> {
                Path2D p = poly(9, 1.5, 14.5, 9, 11, 16, 7, 16, 3.5, 9);
                g.draw(p);
                g.draw(new Line2D.Double(9, 1.5, 9, 8));
                g.fill(new Ellipse2D.Double(7.6, 8, 2.8, 2.8));
            }
            case ROTATE -> {
                g.draw(new Arc2D.Double(3, 3, 12, 12, 90, 270, Arc2D.OPEN));
                g.fill(poly(9, 0.5, 13, 3, 9, 5.5));
            }
            case SCALE -> {
                g.draw(new Rectangle2D.Double(2.5, 9.5, 6, 6));
                g.draw(open(2.5, 6, 2.5, 2.5, 15.5, 2.5, 15.5, 15.5, 12, 15.5));
                g.draw(new Line2D.Double(8.5, 9.5, 13, 5));
                g.fill(poly(14, 4, 9.5, 4.8, 13.2, 8.5));
            }
            case SEW -> {
                g.draw(new Line2D.Double(3.5, 2, 3.5, 16));
                g.draw(new Line2D.Double(14.5, 2, 14.5, 16));
                g.setStroke(new BasicStroke(1.2f));
                for (int k = 0; k < 4; k++) g.draw(new Line2D.Double(3.5, 3.5 + 3.7 * k, 14.5, 3.5 + 3.7 * k));
            }
            case STROKE -> {
                Path2D p = new Path2D.Double();
                p.moveTo(5, 12);
                p.curveTo(8, 4, 11, 16, 16, 7);
                g.setColor(EditorStyle.STROKE);
                g.setStroke(new BasicStroke(2f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
                g.draw(p);
                g.fill(new Ellipse2D.Double(0.5, 8.5, 8, 8));
                g.setColor(Color.WHITE);
                g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 7));
                g.drawString("1", 2.6f, 15f);
            }
            case DUPLICATE -> {
                g.draw(new Rectangle2D.Double(2.5, 2.5, 9, 9));
                g.draw(new Rectangle2D.Double(6.5, 6.5, 9, 9));
            }
            case MIRROR -> {
                g.draw(poly(7, 3, 7, 15, 1.5, 15));
                g.fill(poly(11, 3, 11, 15, 16.5, 15));
                g.setStroke(new BasicStroke(1f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_MITER, 10f, new float[] {2f, 2f}, 0f));
                g.draw(new Line2D.Double(9, 1, 9, 17));
            }
            case FLIP -> {
                g.setColor(EditorStyle.FRONT);
                g.fill(poly(2.5, 3, 15.5, 3, 2.5, 15));
                g.setColor(EditorStyle.BACK);
                g.fill(poly(15.5, 3, 15.5, 15, 2.5, 15));
                g.setColor(fg);
                g.draw(new Rectangle2D.Double(2.5, 3, 13, 12));
            }
            case DELETE -> {
                g.draw(new Line2D.Double(3, 4.5, 15, 4.5));
                g.draw(open(7, 4.5, 7.5, 2.5, 10.5, 2.5, 11, 4.5));
                g.draw(open(4.5, 4.5, 5.5, 16, 12.5, 16, 13.5, 4.5));
                g.draw(new Line2D.Double(7.5, 7.5, 7.8, 13));
                g.draw(new Line2D.Double(10.5, 7.5, 10.2, 13));
            }
            case RENUMBER -> {
                g.setFont(new Font(Font.SANS_SERIF, Font.BOLD, 9));
                g.drawString("123", 0.5f, 12.5f);
                g.setStroke(new BasicStroke(1f));
                g.draw(new Line2D.Double(1, 15, 17, 15));
            }
            case UNDO, REDO -> {
                Graphics2D h = (Graphics2D) g.create();
                if (glyph == Glyph.REDO) {
                    h.translate(SIZE, 0);
                    h.scale(-1, 1);
                }
                Path2D p = new Path2D.Double();
                p.moveTo(5, 7);
                p.lineTo(11, 7);
                p.curveTo(17, 7, 17, 15, 11, 15);
                p.lineTo(7, 15);
                h.draw(p);
                h.fill(poly(1.5, 7, 6, 3, 6, 11));
                h.dispose();
            }
            case SNAP -> {
                Path2D p = new Path2D.Double();
                p.moveTo(4, 3);
                p.lineTo(4, 9);
                p.curveTo(4, 17, 14, 17, 14, 9);
                p.lineTo(14, 3);
                g.setStroke(new BasicStroke(3f, BasicStroke.CAP_BUTT, BasicStroke.JOIN_ROUND));
                g.draw(p);
                g.setColor(EditorStyle.WARNING);
                g.fill(new Rectangle2D.Double(2.5, 2, 3, 3));
                g.fill(new Rectangle2D.Double(12.5, 2, 3, 3));
            }
            case MESH -> {
                g.setStroke(new BasicStroke(1.1f, BasicStroke.CAP_ROUND, BasicStroke.JOIN_ROUND));
                g.draw(poly(9, 2, 16, 15, 2, 15));
                g.draw(poly(5.5, 8.5, 12.5, 8.5, 9, 15));
            }
            default -> throw new IllegalStateException("no drawing for " + glyph);
        }
    }

    private static void square(Graphics2D g, double x, double y) {
        g.fill(new Rectangle2D.Double(x - 2, y - 2, 4, 4));
    }

    /** A closed polygon through packed xy points. */
    private static Path2D poly(double... xy) {
        Path2D p = open(xy);
        p.closePath();
        return p;
    }

    /** An open polyline through packed xy points. */
    private static Path2D open(double... xy) {
        Path2D.Double p = new Path2D.Double();
        p.moveTo(xy[0], xy[1]);
        for (int i = 2; i < xy.length; i += 2) p.lineTo(xy[i], xy[i + 1]);
        return p;
    }
}
