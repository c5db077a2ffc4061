package dev.kitsuke.ui.view3d;

import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.GlUnavailableException;
import dev.kitsuke.render.Palette;
import dev.kitsuke.render.Renderer;
import dev.kitsuke.render.ViewPreset;
import java.awt.Color;
import java.awt.Dimension;
import java.awt.FontMetrics;
import java.awt.Graphics;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.event.ComponentAdapter;
import java.awt.event.ComponentEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.awt.image.BufferedImage;
import java.util.concurrent.CompletionException;
import javax.swing.AbstractAction;
import javax.swing.JComponent;
import javax.swing.JPanel;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;

/**
 * The 3D view: frames drawn offscreen by a {@link Renderer} and painted into this lightweight
 * panel. Left or right drag turns the scene (virtual trackball; left goes to the active
 * {@link View3DTool} when there is one), middle drag or Shift+drag pans, the wheel zooms; with the
 * panel focused, F, B and S look from the front, back and side, R or Home resets. Without OpenGL
 * the panel says "3D view unavailable: &lt;reason&gt;" and the rest of the window works as usual.
 * Left clicks that no tool takes go to the {@link #addClickListener click listeners}.
 * <p>
 * Frames are asked for on the event thread and drawn on the GL thread, one at a time: changes made
 * while a frame is being drawn are gathered into the next one.
 */
public final class View3DPanel extends JPanel {
    private static final long serialVersionUID = 1L;

    private final transient Renderer renderer;
    private final String unavailable;
    private final transient Camera camera = new Camera();
    private final transient Camera frameCamera = new Camera();
    private final transient Camera shownCamera = new Camera();
    private final transient java.util.List<ViewPainter> painters = new java.util.ArrayList<>();
    private transient BufferedImage shown;
    private transient BufferedImage drawing;
    private int shownWidth;
    private int shownHeight;
    private boolean inFlight;
    /** How long the last frame took (event thread). */
    private long lastFrameNanos;
    private boolean disposed;
    private boolean dirty;
    private int lastX;
    private int lastY;
    private transient View3DTool tool;
    private final transient java.util.List<java.util.function.Consumer<MouseEvent>> clickListeners = new java.util.ArrayList<>();

    private View3DPanel(Renderer renderer, String unavailable) {
        this.renderer = renderer;
        this.unavailable = unavailable;
        setBackground(new Color(Palette.BACKGROUND_3D));
        setPreferredSize(new Dimension(600, 700));
        setFocusable(true);
        if (renderer == null) return;
        Navigation nav = new Navigation();
        addMouseListener(nav);
        addMouseMotionListener(nav);
        addMouseWheelListener(nav);
        addComponentListener(new ComponentAdapter() {
            @Override
            public void componentResized(ComponentEvent e) {
                requestFrame();
            }
        });
        bindKey(KeyEvent.VK_F, "front", () -> setView(ViewPreset.FRONT));
        bindKey(KeyEvent.VK_B, "back", () -> setView(ViewPreset.BACK));
        bindKey(KeyEvent.VK_S, "side", () -> setView(ViewPreset.SIDE));
        bindKey(KeyEvent.VK_R, "reset", this::resetView);
        bindKey(KeyEvent.VK_HOME, "reset", this::resetView);
    }

    /**
     * Makes the panel, opening a renderer; when that fails the panel shows why instead.
     *
     * @return the panel
     */
    public static View3DPanel open() {
        try {
            return new View3DPanel(Renderer.open(), null);
        } catch (GlUnavailableException | dev.kitsuke.io.BadInputException e) {
            return new View3DPanel(null, e.getMessage());
        }
    }

    private void bindKey(int key, String name, Runnable action) {
        getInputMap(JComponent.WHEN_FOCUSED).put(KeyStroke.getKeyStroke(key, 0), name);
        getActionMap().put(name, new AbstractAction(name) {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(java.awt.event.ActionEvent e) {
                action.run();
            }
        });
    }

    /** @return the renderer, to hand it cloth and overlays; null when the 3D view is unavailable */
    public Renderer renderer() {
        return renderer;
    }

    /** @param next the tool that gets the left button from now on, or null to turn the view with it */
    public void setTool(View3DTool next) {
        tool = next;
        repaint();
    }

    /** @param l hears left clicks (press and release without a drag) that no tool took */
    public void addClickListener(java.util.function.Consumer<MouseEvent> l) {
        clickListeners.add(l);
    }

    /** @return the active tool, or null */
    public View3DTool tool() {
        return tool;
    }

    /** @param painter drawn over every frame, after the painters added before it */
    public void addPainter(ViewPainter painter) {
        painters.add(painter);
        repaint();
    }

    /** @param painter a painter added before */
    public void removePainter(ViewPainter painter) {
        painters.remove(painter);
        repaint();
    }

    /** @return why there is no 3D view, or null when there is one */
    public String unavailableReason() {
        return unavailable;
    }

    /** @return the camera (event thread only); call {@link #requestFrame} after changing it */
    public Camera camera() {
        return camera;
    }

    /**
     * Shows a body and frames the view on it.
     *
     * @param body the body, metres
     */
    public void setBody(TriMesh body) {
        camera.frame(body.bounds(new float[6]));
        if (renderer == null) return;
        renderer.setBody(body);
        requestFrame();
    }

    /** @param preset the side to look from, framing the whole scene */
    public void setView(ViewPreset preset) {
        camera.preset(preset);
        requestFrame();
    }

    /** Front view, whole scene framed. */
    public void resetView() {
        camera.reset();
        requestFrame();
    }

    /** @return how long the last frame took, from the request to the image, nanoseconds (0 before the first) */
    public long lastFrameNanos() {
        return lastFrameNanos;
    }

    /** Asks for a new frame (after changing the camera or the renderer's scene). Event thread. */
    public void requestFrame() {
        dirty = true;
        if (!inFlight) startFrame();
    }

    /**
     * The view as it is on screen, frame and painted marks (stroke numbers) together.
     *
     * @return a new image of the panel's size, or null before the first frame
     */
    public BufferedImage capture() {
        if (shown == null) return null;
        BufferedImage img = new BufferedImage(Math.max(1, getWidth()), Math.max(1, getHeight()), BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        paint(g);
        g.dispose();
        return img;
    }

    /** @return a copy of the frame on screen (in device pixels), or null before the first one */
    public BufferedImage snapshot() {
        if (shown == null) return null;
        BufferedImage copy = new BufferedImage(shown.getWidth(), shown.getHeight(), BufferedImage.TYPE_INT_ARGB);
        copy.getGraphics().drawImage(shown, 0, 0, null);
        return copy;
    }

    private void startFrame() {
        int w = getWidth(), h = getHeight();
        if (renderer == null || disposed || w <= 0 || h <= 0) return;
        // on a scaled (HiDPI) screen draw one GL pixel per device pixel, so the frame stays sharp
        double scale = pixelScale();
        int pw = (int) Math.ceil(w * scale), ph = (int) Math.ceil(h * scale);
        if (drawing == null || drawing.getWidth() != pw || drawing.getHeight() != ph) {
            drawing = new BufferedImage(pw, ph, BufferedImage.TYPE_INT_ARGB);
        }
        frameCamera.set(camera.update(w, h));
        inFlight = true;
        dirty = false;
        long start = System.nanoTime();
        renderer.render(frameCamera, drawing).whenComplete((image, failure) -> SwingUtilities.invokeLater(() -> {
            inFlight = false;
            lastFrameNanos = System.nanoTime() - start;
            if (disposed) return;
            if (failure != null) {
                Throwable cause = failure instanceof CompletionException && failure.getCause() != null ? failure.getCause() : failure;
                System.err.println("3D frame failed: " + cause);
                return;
            }
            BufferedImage swap = shown;
            shown = drawing;
            drawing = swap;
            // painters place marks in panel units: the same view, at the panel's size
            shownCamera.set(frameCamera).update(w, h);
            shownWidth = w;
            shownHeight = h;
            repaint();
            if (dirty) startFrame();
        }));
    }

    private double pixelScale() {
        java.awt.GraphicsConfiguration gc = getGraphicsConfiguration();
        double s = gc == null ? 1 : gc.getDefaultTransform().getScaleX();
        return Math.max(1, Math.min(4, s));
    }

    @Override
    protected void paintComponent(Graphics g) {
        super.paintComponent(g);
        if (shown != null) {
            g.drawImage(shown, 0, 0, shownWidth, shownHeight, null);
            Graphics2D g2 = (Graphics2D) g.create();
            g2.setRenderingHint(RenderingHints.KEY_ANTIALIASING, RenderingHints.VALUE_ANTIALIAS_ON);
            g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
            for (ViewPainter p : painters) p.paint(g2, shownCamera);
            if (tool != null) tool.paint(g2, shownCamera);
            g2.dispose();
            return;
        }
        if (unavailable == null) return;
        Graphics2D g2 = (Graphics2D) g;
        g2.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g2.setColor(new Color(0xD0D4DA));
        String text = "3D view unavailable: " + unavailable;
        FontMetrics fm = g2.getFontMetrics();
        int y = getHeight() / 2;
        // wrap the reason to the panel's width: it can be long (one clause per kind of context tried)
        StringBuilder line = new StringBuilder();
        for (String word : text.split(" ")) {
            if (line.length() > 0 && fm.stringWidth(line + " " + word) > getWidth() - 24) {
                g2.drawString(line.toString(), 12, y);
                y += fm.getHeight();
                line.setLength(0);
            }
            if (line.length() > 0) line.append(' ');
            line.append(word);
        }
        g2.drawString(line.toString(), 12, y);
    }

    /** Frees the renderer (when the window closes). */
    public void dispose() {
        disposed = true;
        if (renderer != null) renderer.close();
    }

    /** Mouse navigation: trackball, pan, zoom. */
    /** Mouse: the active tool gets the left button; right drag turns, middle or Shift drag pans, the wheel zooms. */
    private final class Navigation extends MouseAdapter {
        private boolean panning;
        private boolean toTool;
        private boolean moved;

        @Override
        public void mousePressed(MouseEvent e) {
            requestFocusInWindow();
            camera.update(getWidth(), getHeight());
            lastX = e.getX();
            lastY = e.getY();
            panning = SwingUtilities.isMiddleMouseButton(e) || e.isShiftDown();
            moved = false;
            toTool = tool != null && !panning && SwingUtilities.isLeftMouseButton(e);
            if (toTool) tool.pressed(e, camera);
        }

        @Override
        public void mouseDragged(MouseEvent e) {
            camera.update(getWidth(), getHeight());
            if (toTool) {
                tool.dragged(e, camera);
                return;
            }
            // a few pixels of jitter still count as a click
            if (!moved && Math.abs(e.getX() - lastX) + Math.abs(e.getY() - lastY) < 3) return;
            moved = true;
            if (panning) {
                camera.pan(e.getX() - lastX, e.getY() - lastY);
            } else {
                camera.rotate(lastX, lastY, e.getX(), e.getY());
            }
            lastX = e.getX();
            lastY = e.getY();
            requestFrame();
        }

        @Override
        public void mouseReleased(MouseEvent e) {
            if (toTool) {
                tool.released(e, camera.update(getWidth(), getHeight()));
            } else if (!moved && SwingUtilities.isLeftMouseButton(e)) {
                for (var l : java.util.List.copyOf(clickListeners)) l.accept(e);
            }
            toTool = false;
        }

        @Override
        public void mouseMoved(MouseEvent e) {
            if (tool != null) tool.moved(e, camera.update(getWidth(), getHeight()));
        }

        @Override
        public void mouseWheelMoved(MouseWheelEvent e) {
            if (tool != null && tool.wheel(e, camera.update(getWidth(), getHeight()))) return;
            camera.zoom((float) -e.getPreciseWheelRotation());
            requestFrame();
        }
    }
}
