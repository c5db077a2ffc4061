package dev.kitsuke.ui;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.Insets;
import java.awt.LayoutManager;

/**
 * Lays out the status bar: the message on the left and, on the right, the figures, the progress and the
 * scene facts, in one row when they all fit at their preferred widths; otherwise in two rows, the message
 * alone on the first (the whole width), the rest right-aligned below it. What still does not fit is
 * narrowed, the figures first and the message last: a narrowed label ends in "…" and its tooltip says it
 * whole. The height asked for follows the width the bar has (its parent's, which a window resize has set
 * before it lays out its children).
 */
final class StatusLayout implements LayoutManager {
    /** Pixels between the parts of a row. */
    static final int GAP = 12;
    /** Pixels between the two rows. */
    static final int ROW_GAP = 2;

    private final Component message;
    /** The right-hand parts, left to right; the first is narrowed first when they do not fit. */
    private final Component[] right;

    /**
     * @param message the message (left, or the first row)
     * @param right   the parts on the right, left to right; the first gives way first, then the last, then the others
     */
    StatusLayout(Component message, Component... right) {
        this.message = message;
        this.right = right.clone();
    }

    /**
     * @param width the bar's whole width, pixels, or 0 when not known yet
     * @param in    its insets
     * @return whether the message and the right-hand parts take two rows at that width
     */
    boolean twoRows(int width, Insets in) {
        int inner = width - in.left - in.right;
        return width > 0 && message.getPreferredSize().width + GAP + rightWidth() > inner;
    }

    @Override
    public Dimension preferredLayoutSize(Container parent) {
        Insets in = parent.getInsets();
        int width = parent.getParent() != null && parent.getParent().getWidth() > 0 ? parent.getParent().getWidth() : parent.getWidth();
        int h = rightHeight(), m = message.getPreferredSize().height;
        int rows = twoRows(width, in) ? m + ROW_GAP + h : Math.max(m, h);
        return new Dimension(message.getPreferredSize().width + GAP + rightWidth() + in.left + in.right, rows + in.top + in.bottom);
    }

    @Override
    public Dimension minimumLayoutSize(Container parent) {
        Dimension d = preferredLayoutSize(parent);
        return new Dimension(0, d.height);
    }

    @Override
    public void layoutContainer(Container parent) {
        Insets in = parent.getInsets();
        int x0 = in.left, inner = Math.max(0, parent.getWidth() - in.left - in.right), y = in.top;
        int height = parent.getHeight() - in.top - in.bottom;
        int[] w = rightWidths(inner);
        int used = 0;
        for (int i = 0; i < right.length; i++) used += w[i] + (w[i] > 0 && used > 0 ? GAP : 0);
        int rowH = rightHeight();
        int ry;
        if (twoRows(parent.getWidth(), in)) {
            int m = message.getPreferredSize().height;
            message.setBounds(x0, y, inner, m);
            ry = y + m + ROW_GAP;
        } else {
            message.setBounds(x0, y, Math.max(0, inner - used - (used > 0 ? GAP : 0)), height);
            ry = y;
            rowH = height;
        }
        int x = x0 + inner - used;
        for (int i = 0; i < right.length; i++) {
            right[i].setBounds(x, ry, w[i], rowH);
            if (w[i] > 0) x += w[i] + GAP;
        }
    }

    /** The right-hand parts' widths in a row of the given width: preferred, narrowed in order when they do not fit. */
    private int[] rightWidths(int inner) {
        int[] w = new int[right.length];
        int need = 0;
        for (int i = 0; i < right.length; i++) {
            w[i] = right[i].isVisible() ? right[i].getPreferredSize().width : 0;
            need += w[i] + (w[i] > 0 && need > 0 ? GAP : 0);
        }
        int over = need - inner;
        int[] order = new int[right.length];
        order[0] = 0;
        for (int i = 1; i < right.length; i++) order[i] = right.length - i;
        for (int k = 0; k < order.length && over > 0; k++) {
            int i = order[k], cut = Math.min(over, w[i]);
            w[i] -= cut;
            over -= cut;
        }
        return w;
    }

    private int rightWidth() {
        int need = 0;
        for (Component c : right) {
            int w = c.isVisible() ? c.getPreferredSize().width : 0;
            need += w + (w > 0 && need > 0 ? GAP : 0);
        }
        return need;
    }

    private int rightHeight() {
        int h = 0;
        for (Component c : right) if (c.isVisible()) h = Math.max(h, c.getPreferredSize().height);
        return h;
    }

    @Override
    public void addLayoutComponent(String name, Component comp) {
        // the parts are given to the constructor
    }

    @Override
    public void removeLayoutComponent(Component comp) {
        // the parts are given to the constructor
    }
}
