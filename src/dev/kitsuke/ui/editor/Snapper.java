package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import java.util.Set;

/**
 * Snaps layout points (metres) to outline points of the pattern, else to grid lines, when they lie
 * within a tolerance; off, it returns points unchanged. Points win over the grid; each axis snaps to
 * its grid line on its own, so a point can slide along a line.
 */
public final class Snapper {
    /** What a point snapped to. */
    public enum Kind {
        /** nothing: the point is unchanged */
        NONE,
        /** one or both grid lines */
        GRID,
        /** an outline point of a piece (or of a piece being drawn) */
        POINT
    }

    /**
     * A snapped point.
     *
     * @param x    layout x, metres
     * @param y    layout y, metres
     * @param kind what it snapped to
     */
    public record Result(double x, double y, Kind kind) {
    }

    private boolean enabled = true;
    private double gridStep = 0.01;

    /** @return true when snapping is on */
    public boolean isEnabled() {
        return enabled;
    }

    /** @param on turns snapping on or off */
    public void setEnabled(boolean on) {
        enabled = on;
    }

    /** @return the grid spacing, metres */
    public double gridStep() {
        return gridStep;
    }

    /** @param step the grid spacing, metres, > 0 */
    public void setGridStep(double step) {
        if (!(step > 0)) throw new IllegalArgumentException("grid step must be positive: " + step);
        gridStep = step;
    }

    /**
     * Snaps a point.
     *
     * @param p          the pattern whose outline points attract
     * @param x          layout x, metres
     * @param y          layout y, metres
     * @param tolerance  snapping distance, metres (a few pixels at the current zoom)
     * @param skipPieces pieces whose points do not attract (the ones being moved)
     * @param skipPiece  with {@code skipVertex}, one outline point that does not attract (the one dragged), or -1
     * @param skipVertex the vertex index of that point
     * @param extra      more attracting points, #E*2 packed layout xy (a piece being drawn), may be empty
     * @return the snapped point
     */
    public Result snap(Pattern p, double x, double y, double tolerance, Set<Integer> skipPieces, int skipPiece, int skipVertex, double[] extra) {
        if (!enabled) return new Result(x, y, Kind.NONE);
        double best = tolerance, bx = 0, by = 0;
        boolean found = false;
        double[] q = new double[2];
        for (int i = 0; i < p.pieces().size(); i++) {
            if (skipPieces.contains(i)) continue;
            Piece pc = p.pieces().get(i);
            Outline o = pc.outline();
            for (int v = 0; v < o.size(); v++) {
                if (i == skipPiece && v == skipVertex) continue;
                pc.toLayout(o.vertexX(v), o.vertexY(v), q);
                double d = Math.hypot(q[0] - x, q[1] - y);
                if (d <= best) {
                    best = d;
                    bx = q[0];
                    by = q[1];
                    found = true;
                }
            }
        }
        for (int k = 0; k + 1 < extra.length; k += 2) {
            double d = Math.hypot(extra[k] - x, extra[k + 1] - y);
            if (d <= best) {
                best = d;
                bx = extra[k];
                by = extra[k + 1];
                found = true;
            }
        }
        if (found) return new Result(bx, by, Kind.POINT);
        double gx = Math.rint(x / gridStep) * gridStep, gy = Math.rint(y / gridStep) * gridStep;
        boolean sx = Math.abs(gx - x) <= tolerance, sy = Math.abs(gy - y) <= tolerance;
        if (!sx && !sy) return new Result(x, y, Kind.NONE);
        return new Result(sx ? gx : x, sy ? gy : y, Kind.GRID);
    }
}
