package dev.kitsuke.ui.editor;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.PatternMesher;
import dev.kitsuke.pattern.Piece;
import java.awt.BasicStroke;
import java.awt.Graphics2D;
import java.awt.geom.Path2D;
import java.util.concurrent.ExecutionException;
import java.util.function.Consumer;
import java.util.function.DoubleConsumer;
import javax.swing.SwingWorker;

/**
 * The wireframe toggle: the pattern meshed by {@link PatternMesher} at the user's edge length, drawn
 * over the pieces. Meshing runs on a {@link SwingWorker}, off the event thread; a result for a pattern
 * that has changed meanwhile is dropped and the newest pattern meshed instead. Each triangle is drawn
 * at its own piece's rest corners, so welded seam vertices do not pull lines across pieces.
 */
public final class MeshOverlay implements CanvasLayer {
    private boolean enabled;
    private double edgeLength = PatternMesher.DEFAULT_EDGE_LENGTH;
    private Pattern meshed, wanted, running;
    private PatternMesh mesh;
    private Path2D.Double path;
    private final Consumer<String> status;
    private final Runnable repaint;
    private DoubleConsumer edgeLengthChanged = s -> { };

    /**
     * @param status  receives a line for the status bar after each meshing (counts, or why it failed)
     * @param repaint asks for the canvas to be drawn again
     */
    public MeshOverlay(Consumer<String> status, Runnable repaint) {
        this.status = status;
        this.repaint = repaint;
    }

    /** @return true when the wireframe is shown */
    public boolean isEnabled() {
        return enabled;
    }

    /** @return the target edge length, metres */
    public double edgeLength() {
        return edgeLength;
    }

    /** @return the mesh shown, or null */
    public PatternMesh mesh() {
        return mesh;
    }

    /** @return the pattern the shown mesh was made from, or null */
    public Pattern meshedPattern() {
        return meshed;
    }

    /**
     * @param on      shows or hides the wireframe
     * @param pattern the current pattern, meshed when shown
     */
    public void setEnabled(boolean on, Pattern pattern) {
        enabled = on;
        if (on) update(pattern);
        repaint.run();
    }

    /**
     * @param s       the target edge length, metres
     * @param pattern the current pattern, meshed again when shown
     */
    public void setEdgeLength(double s, Pattern pattern) {
        if (s == edgeLength) return;
        edgeLength = s;
        meshed = null;
        if (enabled) update(pattern);
        // the field shows what the wrap will use, however it was set (a project opened, a test)
        edgeLengthChanged.accept(s);
    }

    /** @param listener told each new edge length, metres (the one listener: the editor's field) */
    public void onEdgeLength(DoubleConsumer listener) {
        edgeLengthChanged = listener;
    }

    /**
     * Meshes the pattern in the background if the wireframe is shown and the mesh is not of this pattern.
     *
     * @param pattern the current pattern
     */
    public void update(Pattern pattern) {
        if (!enabled || pattern.equals(meshed)) return;
        wanted = pattern;
        if (running != null) return;
        running = pattern;
        Pattern job = pattern;
        double s = edgeLength;
        new SwingWorker<PatternMesh, Void>() {
            @Override
            protected PatternMesh doInBackground() {
                return PatternMesher.mesh(job, s);
            }

            @Override
            protected void done() {
                Pattern made = job;
                running = null;
                try {
                    accept(made, s, get());
                } catch (ExecutionException e) {
                    fail(made, e.getCause());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                if (enabled && wanted != null && !wanted.equals(meshed)) update(wanted);
            }
        }.execute();
    }

    /**
     * Meshes on the calling thread (for tests and scripted use).
     *
     * @param pattern the pattern
     */
    public void meshNow(Pattern pattern) {
        try {
            accept(pattern, edgeLength, PatternMesher.mesh(pattern, edgeLength));
        } catch (BadInputException | IllegalArgumentException e) {
            fail(pattern, e);
        }
    }

    private void accept(Pattern p, double s, PatternMesh m) {
        if (s != edgeLength) return;
        meshed = p;
        mesh = m;
        path = wires(p, m);
        status.accept(String.format("Mesh at %.1f cm: %d vertices, %d triangles", s * 100, m.vertexCount(), m.triangleCount()));
        repaint.run();
    }

    private void fail(Pattern p, Throwable why) {
        meshed = p;
        mesh = null;
        path = null;
        status.accept("Cannot mesh: " + why.getMessage());
        repaint.run();
    }

    /** The triangle edges in layout metres, each triangle at its piece's placement. */
    private static Path2D.Double wires(Pattern p, PatternMesh m) {
        Path2D.Double path = new Path2D.Double(Path2D.WIND_NON_ZERO, 6 * m.triangleCount());
        float[] uv = m.cornerUv();
        int[] tp = m.triPiece();
        double[] a = new double[2];
        for (int f = 0; f < m.triangleCount(); f++) {
            Piece pc = p.pieces().get(tp[f]);
            for (int k = 0; k < 3; k++) {
                pc.toLayout(uv[6 * f + 2 * k], uv[6 * f + 2 * k + 1], a);
                if (k == 0) path.moveTo(a[0], a[1]); else path.lineTo(a[0], a[1]);
            }
            path.closePath();
        }
        return path;
    }

    /** Draws the wireframe when it is shown and made from the pattern on screen. */
    @Override
    public void paint(Graphics2D g, ViewTransform view) {
        if (!enabled || path == null) return;
        g.setColor(EditorStyle.WIRE);
        g.setStroke(new BasicStroke(0.7f));
        g.draw(view.toScreen().createTransformedShape(path));
    }

    /**
     * @param shown the pattern on screen
     * @return true when the wireframe is of that pattern (not stale)
     */
    public boolean showsPattern(Pattern shown) {
        return path != null && shown.equals(meshed);
    }
}
