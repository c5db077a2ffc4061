package dev.kitsuke.ui.view3d;

import dev.kitsuke.render.Camera;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.util.Locale;

/**
 * The strain map's colours and its legend: each cloth triangle coloured by its strain, from blue (at
 * rest) through green and yellow (the 10 % quality bar) to red ({@link #FULL_SCALE} and beyond);
 * triangles with a corner that is not a number are magenta. The legend is a colour bar in the view's
 * lower left corner.
 */
public final class StrainMap implements ViewPainter {
    /** Strain drawn in full red. */
    public static final float FULL_SCALE = 0.2f;
    /** Triangles whose strain is not a number. */
    public static final int NAN_COLOR = 0xFF00FF;
    private static final float[] STOPS = {0f, 0.025f, 0.05f, 0.1f, 0.2f};
    private static final int[] COLORS = {0x2B59C3, 0x2EC4B6, 0x5CC93B, 0xF4D03F, 0xE53935};

    private final String what;

    /** @param what the strain shown, for the legend's title ("edge strain |l / l0 - 1|") */
    public StrainMap(String what) {
        this.what = what;
    }

    /**
     * @param strain a strain (0 at rest)
     * @return its colour {@code 0xRRGGBB}
     */
    public static int color(float strain) {
        if (Float.isNaN(strain)) return NAN_COLOR;
        float s = Math.max(0, Math.min(FULL_SCALE, strain));
        int i = 0;
        while (i < STOPS.length - 2 && s > STOPS[i + 1]) i++;
        float t = (s - STOPS[i]) / (STOPS[i + 1] - STOPS[i]);
        int a = COLORS[i], b = COLORS[i + 1];
        int r = lerp((a >> 16) & 0xFF, (b >> 16) & 0xFF, t), g = lerp((a >> 8) & 0xFF, (b >> 8) & 0xFF, t), bl = lerp(a & 0xFF, b & 0xFF, t);
        return (r << 16) | (g << 8) | bl;
    }

    private static int lerp(int a, int b, float t) {
        return Math.round(a + (b - a) * t);
    }

    /**
     * @param strain #F strains
     * @param dest   #F receives their colours
     * @return dest
     */
    public static int[] colors(float[] strain, int[] dest) {
        for (int f = 0; f < strain.length; f++) dest[f] = color(strain[f]);
        return dest;
    }

    @Override
    public void paint(Graphics2D g, Camera camera) {
        FontMetrics fm = g.getFontMetrics();
        int w = 180, h = 12, x = 16, y = camera.height() - 16 - h - fm.getHeight() * 2;
        g.setColor(new Color(0, 0, 0, 140));
        g.fillRoundRect(x - 8, y - fm.getHeight() - 6, w + 16, h + fm.getHeight() * 2 + 14, 8, 8);
        g.setColor(Color.WHITE);
        g.drawString(what, x, y - 4);
        for (int i = 0; i < w; i++) {
            g.setColor(new Color(color(FULL_SCALE * i / (w - 1))));
            g.drawLine(x + i, y, x + i, y + h);
        }
        g.setColor(Color.WHITE);
        g.setStroke(new BasicStroke(1f));
        for (float tick : new float[] {0f, 0.05f, 0.1f, 0.2f}) {
            int tx = x + Math.round(tick / FULL_SCALE * (w - 1));
            g.drawLine(tx, y + h, tx, y + h + 3);
            String label = String.format(Locale.ROOT, tick == FULL_SCALE ? "\u2265%.0f%%" : "%.0f%%", 100 * tick);
            int lx = Math.max(x - 4, Math.min(x + w + 4 - fm.stringWidth(label), tx - fm.stringWidth(label) / 2));
            g.drawString(label, lx, y + h + 3 + fm.getAscent());
        }
    }
}
