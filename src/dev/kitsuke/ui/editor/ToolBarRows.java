package dev.kitsuke.ui.editor;

import java.awt.Component;
import java.awt.Container;
import java.awt.Dimension;
import java.awt.FlowLayout;
import java.awt.Insets;
import javax.swing.JSeparator;
import javax.swing.JToolBar;

/**
 * A tool bar layout that wraps: what does not fit the width goes on to another row, so that every control
 * stays in reach in a narrow window (a tool bar's own layout cuts the rest off). Separators take the height
 * of their row.
 */
public final class ToolBarRows extends FlowLayout {
    private static final long serialVersionUID = 1L;

    private ToolBarRows() {
        super(LEFT, 0, 0);
        setAlignOnBaseline(false);
    }

    /**
     * @param bar a horizontal tool bar
     * @return the same bar, its controls laid out in as many rows as its width needs
     */
    public static JToolBar wrap(JToolBar bar) {
        bar.setLayout(new ToolBarRows());
        return bar;
    }

    @Override
    public Dimension preferredLayoutSize(Container target) {
        return size(target, true);
    }

    @Override
    public Dimension minimumLayoutSize(Container target) {
        return size(target, false);
    }

    @Override
    public void layoutContainer(Container target) {
        super.layoutContainer(target);
        synchronized (target.getTreeLock()) {
            // the height was asked before the new width was known: ask again at this width
            if (target.getWidth() > 0 && size(target, true).height != target.getHeight()) javax.swing.SwingUtilities.invokeLater(target::revalidate);
            // a separator's own height is nothing: it spans the controls beside it
            for (Component c : target.getComponents()) {
                if (!(c instanceof JSeparator)) continue;
                // the row's controls are those beside whose middle the separator stands
                int top = c.getY(), bottom = c.getY() + c.getHeight();
                for (Component o : target.getComponents()) {
                    if (o == c || o instanceof JSeparator || c.getY() < o.getY() || c.getY() > o.getY() + o.getHeight()) continue;
                    top = Math.min(top, o.getY());
                    bottom = Math.max(bottom, o.getY() + o.getHeight());
                }
                c.setBounds(c.getX(), top, c.getWidth(), bottom - top);
            }
        }
    }

    /** The rows' size at the width the container has (its parent's, before it has one of its own). */
    private Dimension size(Container target, boolean preferred) {
        synchronized (target.getTreeLock()) {
            Container sized = target;
            while (sized.getWidth() == 0 && sized.getParent() != null) sized = sized.getParent();
            Insets in = target.getInsets();
            int room = sized.getWidth() == 0 ? Integer.MAX_VALUE : sized.getWidth() - in.left - in.right;
            int width = 0, height = 0, rowWidth = 0, rowHeight = 0;
            for (Component c : target.getComponents()) {
                if (!c.isVisible()) continue;
                Dimension d = preferred ? c.getPreferredSize() : c.getMinimumSize();
                if (rowWidth > 0 && rowWidth + d.width > room) {
                    width = Math.max(width, rowWidth);
                    height += rowHeight;
                    rowWidth = 0;
                    rowHeight = 0;
                }
                rowWidth += d.width;
                rowHeight = Math.max(rowHeight, d.height);
            }
            width = Math.max(width, rowWidth);
            height += rowHeight;
            // the minimum is one control wide: the pane may be made narrower, the rest wraps
            if (!preferred) width = 0;
            return new Dimension(width + in.left + in.right, height + in.top + in.bottom);
        }
    }
}
