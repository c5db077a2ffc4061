package dev.kitsuke.ui.editor;

import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Point2D;
import java.util.Locale;
import javax.swing.JLabel;

/**
 * The right end of the editor's status bar: where the cursor is on the pattern and the view's scale
 * ("x 12.0 cm   y 3.5 cm   2 px/cm"), kept up as the mouse moves and as the wheel zooms.
 */
final class CursorReadout extends MouseAdapter {
    private final JLabel label = new JLabel(" ");
    private final PatternCanvas canvas;

    /** @param canvas the canvas whose cursor and scale it shows (it listens there) */
    CursorReadout(PatternCanvas canvas) {
        this.canvas = canvas;
        canvas.addMouseMotionListener(this);
        // added after the canvas's own wheel zoom: it reads the new scale
        canvas.addMouseWheelListener(this);
    }

    /** @return the label */
    JLabel label() {
        return label;
    }

    /** Blank until the mouse moves again (the view jumped: the position shown is stale). */
    void clear() {
        label.setText(" ");
    }

    /** @return what it shows, blank until the mouse moves */
    String text() {
        return label.getText();
    }

    @Override
    public void mouseMoved(MouseEvent e) {
        show(e);
    }

    @Override
    public void mouseDragged(MouseEvent e) {
        show(e);
    }

    @Override
    public void mouseWheelMoved(MouseWheelEvent e) {
        show(e);
    }

    private void show(MouseEvent e) {
        Point2D p = canvas.view().toPattern(e.getX(), e.getY(), new Point2D.Double());
        label.setText(String.format(Locale.ROOT, "x %.1f cm   y %.1f cm   %.0f px/cm", p.getX() * 100, p.getY() * 100, canvas.view().scale() / 100));
    }
}
