package dev.kitsuke.ui.editor;

import java.awt.Color;
import java.awt.Font;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.List;

/**
 * Places the labels of one paint so that none covers another (two seams side by side, such as the
 * undersides of two sleeves laid out next to each other) or a place kept free ({@link #reserve}, a
 * stroke's number): a label goes where it is asked, else the nearest free place below or above, a
 * label's height at a time, up to {@value #TRIES} each way. Where none of those is free it takes the
 * one it overlaps least, a kept place counting {@value #KEPT_WEIGHT} times as much as a label (the first
 * such place on a tie). Make one per paint.
 */
final class LabelPlacer {
    /** Steps of one label height tried each way. */
    static final int TRIES = 3;
    /** How much more overlapping a kept place costs than overlapping a label. */
    static final double KEPT_WEIGHT = 100;
    private final List<Rectangle2D> placed = new ArrayList<>();
    private final List<Rectangle2D> kept = new ArrayList<>();

    /**
     * Paints a label ({@link EditorStyle#paintLabel}) centred at (sx, sy), or the nearest free place below
     * or above it.
     *
     * @return the screen y it was painted at
     */
    double paint(Graphics2D g, String text, double sx, double sy, Color fg, Font font) {
        g.setFont(font);
        FontMetrics fm = g.getFontMetrics();
        double w = fm.stringWidth(text) + 8, h = fm.getAscent() + fm.getDescent() + 3;
        double y = sy, least = Double.POSITIVE_INFINITY;
        for (int k = 0; k <= 2 * TRIES; k++) {
            // 0, +1, -1, +2, -2, ... label heights (a little apart)
            double dy = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1) * (h + 2);
            double cost = overlap(sx - w / 2, sy + dy - h / 2, w, h);
            if (cost < least) {
                least = cost;
                y = sy + dy;
            }
            if (cost == 0) break;
        }
        placed.add(new Rectangle2D.Double(sx - w / 2, y - h / 2, w, h));
        EditorStyle.paintLabel(g, text, sx, y, fg, font);
        return y;
    }

    /** Keeps a screen rectangle free of the labels painted after this (x, y: its top left corner, pixels). */
    void reserve(double x, double y, double w, double h) {
        kept.add(new Rectangle2D.Double(x, y, w, h));
    }

    /** The area a label there would cover of the labels placed before, plus that of kept places, weighted. */
    private double overlap(double x, double y, double w, double h) {
        Rectangle2D r = new Rectangle2D.Double(x, y, w, h);
        double sum = 0;
        for (Rectangle2D p : placed) sum += area(r, p);
        for (Rectangle2D k : kept) sum += KEPT_WEIGHT * area(r, k);
        return sum;
    }

    private static double area(Rectangle2D a, Rectangle2D b) {
        double w = Math.min(a.getMaxX(), b.getMaxX()) - Math.max(a.getMinX(), b.getMinX());
        double h = Math.min(a.getMaxY(), b.getMaxY()) - Math.max(a.getMinY(), b.getMinY());
        return w > 0 && h > 0 ? w * h : 0;
    }
}
