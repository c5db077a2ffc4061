package dev.kitsuke.ui;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.Insets;
import java.awt.LayoutManager;
import javax.swing.JComponent;

/**
 * Lays out the status bar: the message on the left and, on the right, the figures, the progress and the
 * scene facts, in one row when the bar is wide enough for all the right-hand parts at their widest (a
 * progress bar that is hidden, figures as wide as their {@link #SAMPLE}) and {@link #MESSAGE_ROOM} pixels
 * of message; otherwise in two rows, the message alone on the first (the whole width), the rest
 * right-aligned below it. So the height follows the bar's width alone, not what it says: a new message
 * or a wrap starting does not resize the views above. What does not fit is narrowed, the figures first
 * and the message last: a narrowed label ends in "…" and its tooltip says it whole. The height asked for
 * follows the width the bar has (its parent's, which a window resize has set before it lays out its
 * children).
 */
final class StatusLayout implements LayoutManager {
    /** Pixels between the parts of a row. */
    static final int GAP = 12;
    /** Pixels between the two rows. */
    static final int ROW_GAP = 2;
    /** The least room, pixels, the message has beside the right-hand parts in one row. */
    static final int MESSAGE_ROOM = 480;
    /** Client property of a right-hand label: a text as wide as the widest it shows in full (a String); a longer one is cut short. */
    static final String SAMPLE = "kitsuke.statusSample";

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
        return width > 0 && MESSAGE_ROOM + GAP + widestRight() > inner;
    }

    /** The right-hand parts' width at their widest: each shown, and a label as wide as its sample. */
    private int widestRight() {
        int need = 0;
        for (Component c : right) {
            int most = sampleWidth(c);
            int w = most >= 0 ? most : c.getPreferredSize().width;
            need += w + (need > 0 ? GAP : 0);
        }
        return need;
    }

    /** The width of a part's sample text, or -1 when it has none. */
    private static int sampleWidth(Component c) {
        if (!(c instanceof JComponent j) || !(j.getClientProperty(SAMPLE) instanceof String sample)) return -1;
        Insets in = j.getInsets();
        return j.getFontMetrics(j.getFont()).stringWidth(sample) + in.left + in.right;
    }

    /** A shown part's width in a row with room: preferred, but no wider than its sample. */
    private static int shownWidth(Component c) {
        if (!c.isVisible()) return 0;
        int w = c.getPreferredSize().width, most = sampleWidth(c);
        return most >= 0 ? Math.min(w, most) : w;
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
            w[i] = shownWidth(right[i]);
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
            int w = shownWidth(c);
            need += w + (w > 0 && need > 0 ? GAP : 0);
        }
        return need;
    }

    /** The right-hand row's height: the tallest part's, hidden ones too (a progress bar coming does not make it taller). */
    private int rightHeight() {
        int h = 0;
        for (Component c : right) h = Math.max(h, c.getPreferredSize().height);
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
