package dev.kitsuke.ui.editor;

import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.geom.Line2D;
import java.awt.geom.Point2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;

/**
 * The 2D pattern editor's drawing surface: a grid in real units (1 cm lines, labelled 10 cm lines,
 * coarser when zoomed out), pan (middle drag, or Space + drag) and zoom (wheel, about the cursor),
 * {@link CanvasLayer layers} that draw the pattern, and one active {@link EditorTool} that receives
 * the other mouse events in pattern coordinates (metres, x right, y up). Home fits the view.
 */
public final class PatternCanvas extends JComponent {
    private static final long serialVersionUID = 1L;
    /** Grid steps, metres: minor lines use the finest step at least {@link #MIN_MINOR_PX} apart. */
    private static final double[] STEPS = {0.001, 0.005, 0.01, 0.05, 0.1, 0.5, 1, 5, 10};
    private static final double MIN_MINOR_PX = 7;
    private static final Color BACKGROUND = new Color(0x25272B);
    private static final Color MINOR = new Color(0x2F3237);
    private static final Color MAJOR = new Color(0x3C4047);
    private static final Color AXIS = new Color(0x5A6470);
    private static final Color LABEL = new Color(0x8C949E);
    /** Behind a ruler number: the background, a little see-through, so the number reads over a piece. */
    private static final Color LABEL_PATCH = new Color(0x25, 0x27, 0x2B, 0xD0);

    private final ViewTransform view = new ViewTransform();
    private final transient List<CanvasLayer> layers = new ArrayList<>();
    private transient EditorTool tool;
    private final Rectangle2D home = new Rectangle2D.Double(-0.05, -0.05, 1.3, 1.0);
    private boolean fitted;
    private boolean spaceDown;
    private final Point2D.Double cursor = new Point2D.Double();
    private final Point2D.Double scratch = new Point2D.Double();
    private final Line2D.Double line = new Line2D.Double();

    /** An empty canvas showing 1.3 m x 1 m around the origin. */
    public PatternCanvas() {
        setOpaque(true);
        setFocusable(true);
        setPreferredSize(new Dimension(600, 700));
        Mouse mouse = new Mouse();
        addMouseListener(mouse);
        addMouseMotionListener(mouse);
        addMouseWheelListener(mouse);
        addKeyListener(new KeyAdapter() {
            @Override
            public void keyPressed(KeyEvent e) {
                if (e.getKeyCode() == KeyEvent.VK_SPACE) spaceDown = true;
                if (e.getKeyCode() == KeyEvent.VK_HOME) fitView(home);
            }

            @Override
            public void keyReleased(KeyEvent e) {
                if (e.getKeyCode() == KeyEvent.VK_SPACE) spaceDown = false;
            }
        });
        addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                if (!fitted && getWidth() > 0 && getHeight() > 0) fitView(home);
            }
        });
    }

    /** @return the view (pattern to screen); call {@link #repaint()} after changing it */
    public ViewTransform view() {
        return view;
    }

    /**
     * Shows a pattern rectangle whole; Home comes back to it.
     *
     * @param bounds metres
     */
    public void fitView(Rectangle2D bounds) {
        home.setRect(bounds);
        if (getWidth() > 0 && getHeight() > 0) {
            view.fit(bounds.getMinX(), bounds.getMinY(), bounds.getMaxX(), bounds.getMaxY(), getWidth(), getHeight());
            fitted = true;
        }
        repaint();
    }

    /** @param layer drawn over the grid, after the layers added before it */
    public void addLayer(CanvasLayer layer) {
        layers.add(layer);
        repaint();
    }

    /** @param layer a layer added before */
    public void removeLayer(CanvasLayer layer) {
        layers.remove(layer);
        repaint();
    }

    /** @param next the tool that receives mouse events from now on, or null for none */
    public void setTool(EditorTool next) {
        if (tool != null) tool.deactivated();
        tool = next;
        if (tool != null) tool.activated(this);
        repaint();
    }

    /** @return the active tool, or null */
    public EditorTool tool() {
        return tool;
    }

    /**
     * The grid spacing in use.
     *
     * @return minor step, metres
     */
    public double gridStep() {
        for (double s : STEPS) {
            if (s * view.scale() >= MIN_MINOR_PX) return s;
        }
        return STEPS[STEPS.length - 1];
    }

    @Override
    protected void paintComponent(Graphics g0) {
        Graphics2D g = (Graphics2D) g0.create();
        try {
            g.setColor(BACKGROUND);
            g.fillRect(0, 0, getWidth(), getHeight());
            g.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            g.setRenderingHint(RenderingHints.KEY_STROKE_CONTROL, RenderingHints.VALUE_STROKE_PURE);
            paintGrid(g);
            for (CanvasLayer layer : layers) layer.paint(g, view);
            if (tool != null) tool.paint(g, view);
            // the rulers' numbers over everything, as a ruler is: a seam's label or a piece no longer hides them
            paintRulerLabels(g);
        } finally {
            g.dispose();
        }
    }

    private void paintGrid(Graphics2D g) {
        double minor = gridStep();
        double major = major(minor);
        Point2D lo = view.toPattern(0, getHeight(), new Point2D.Double());
        Point2D hi = view.toPattern(getWidth(), 0, new Point2D.Double());
        g.setStroke(new BasicStroke(1f));
        for (int pass = 0; pass < 2; pass++) {
            double step = pass == 0 ? minor : major;
            g.setColor(pass == 0 ? MINOR : MAJOR);
            for (long i = (long) Math.floor(lo.getX() / step); i * step <= hi.getX(); i++) {
                double sx = view.toScreen(i * step, 0, scratch).getX();
                line.setLine(sx, 0, sx, getHeight());
                g.draw(line);
            }
            for (long i = (long) Math.floor(lo.getY() / step); i * step <= hi.getY(); i++) {
                double sy = view.toScreen(0, i * step, scratch).getY();
                line.setLine(0, sy, getWidth(), sy);
                g.draw(line);
            }
        }
        g.setColor(AXIS);
        Point2D o = view.toScreen(0, 0, scratch);
        line.setLine(o.getX(), 0, o.getX(), getHeight());
        g.draw(line);
        line.setLine(0, o.getY(), getWidth(), o.getY());
        g.draw(line);
    }

    /** The numbers on major grid lines far enough apart for the text, along the top and left edges, each on a patch of the background. */
    private void paintRulerLabels(Graphics2D g) {
        double minor = gridStep();
        double major = major(minor);
        Point2D lo = view.toPattern(0, getHeight(), new Point2D.Double());
        Point2D hi = view.toPattern(getWidth(), 0, new Point2D.Double());
        int ascent = g.getFontMetrics().getAscent();
        double label = major;
        for (int k = 0; label * view.scale() < 64 && k < 6; k++) label *= k % 2 == 0 ? 2 : 2.5;
        for (long i = (long) Math.ceil(lo.getX() / label); i * label <= hi.getX(); i++) {
            double sx = view.toScreen(i * label, 0, scratch).getX();
            rulerLabel(g, length(i * label), (float) sx + 3, ascent + 2);
        }
        for (long i = (long) Math.ceil(lo.getY() / label); i * label <= hi.getY(); i++) {
            double sy = view.toScreen(0, i * label, scratch).getY();
            if (sy < 2 * ascent + 4) continue;
            rulerLabel(g, length(i * label), 3, (float) sy - 3);
        }
        String legend = "grid " + length(minor);
        rulerLabel(g, legend, getWidth() - g.getFontMetrics().stringWidth(legend) - 8, getHeight() - 8);
    }

    /** The major grid step over a minor one: every tenth line at a power of ten, else every second. */
    private static double major(double minor) {
        return minor * (minor == 0.001 || minor == 0.01 || minor == 0.1 || minor == 1 ? 10 : 2);
    }

    private static void rulerLabel(Graphics2D g, String text, float x, float baseline) {
        java.awt.FontMetrics fm = g.getFontMetrics();
        g.setColor(LABEL_PATCH);
        g.fill(new java.awt.geom.Rectangle2D.Float(x - 2, baseline - fm.getAscent(), fm.stringWidth(text) + 4, fm.getAscent() + fm.getDescent()));
        g.setColor(LABEL);
        g.drawString(text, x, baseline);
    }

    /** A length for a label: mm below 1 cm, cm below 1 m, else m. */
    static String length(double metres) {
        double a = Math.abs(metres);
        if (a == 0) return "0";
        if (a < 0.00999) return Math.round(metres * 1000) + " mm";
        if (a < 0.999) return Math.round(metres * 100) + " cm";
        return java.math.BigDecimal.valueOf(Math.round(metres * 100)).movePointLeft(2).stripTrailingZeros().toPlainString() + " m";
    }

    /** Navigation first (pan, zoom), the rest to the tool in pattern coordinates. */
    private final class Mouse extends MouseAdapter {
        private boolean panning;
        private int lastX;
        private int lastY;

        @Override
        public void mousePressed(MouseEvent e) {
            requestFocusInWindow();
            lastX = e.getX();
            lastY = e.getY();
            panning = SwingUtilities.isMiddleMouseButton(e) || spaceDown && SwingUtilities.isLeftMouseButton(e);
            if (!panning && tool != null) tool.pressed(e, patternPoint(e));
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            if (panning) {
                view.pan(e.getX() - lastX, e.getY() - lastY);
                lastX = e.getX();
                lastY = e.getY();
                repaint();
            } else if (tool != null) {
                tool.dragged(e, patternPoint(e));
            }
        }

        @Override
        public void mouseReleased(MouseEvent e) {
            if (panning) {
                panning = false;
            } else if (tool != null) {
                tool.released(e, patternPoint(e));
            }
        }

        @Override
        public void mouseMoved(MouseEvent e) {
            if (tool != null) tool.moved(e, patternPoint(e));
        }

        @Override
        public void mouseWheelMoved(MouseWheelEvent e) {
            view.zoomAbout(Math.pow(1.15, -e.getPreciseWheelRotation()), e.getX(), e.getY());
            repaint();
        }

        private Point2D patternPoint(MouseEvent e) {
            return view.toPattern(e.getX(), e.getY(), cursor);
        }
    }
}
