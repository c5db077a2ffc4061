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
 * undersides of two sleeves laid out next to each other): a label that would overlap one placed before
 * goes the nearest free place below or above, a label's height at a time, up to {@value #TRIES} each way;
 * past that it stays where it was asked. Make one per paint.
 */
final class LabelPlacer {
    /** Steps of one label height tried each way. */
    static final int TRIES = 3;
    private final List<Rectangle2D> placed = new ArrayList<>();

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
        double y = sy;
        for (int k = 0; k <= 2 * TRIES; k++) {
            // 0, +1, -1, +2, -2, ... label heights (a little apart)
            double dy = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1) * (h + 2);
            if (free(sx - w / 2, sy + dy - h / 2, w, h)) {
                y = sy + dy;
                break;
            }
        }
        placed.add(new Rectangle2D.Double(sx - w / 2, y - h / 2, w, h));
        EditorStyle.paintLabel(g, text, sx, y, fg, font);
        return y;
    }

    private boolean free(double x, double y, double w, double h) {
        for (Rectangle2D r : placed) {
            if (r.intersects(x, y, w, h)) return false;
        }
        return true;
    }
}
