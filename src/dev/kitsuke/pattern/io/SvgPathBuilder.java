package dev.kitsuke.pattern.io;

import dev.kitsuke.pattern.Edge;
import java.util.ArrayList;
import java.util.List;
import org.apache.batik.parser.PathHandler;

/**
 * Collects SVG path data, as Batik's {@code PathParser} reports it, into subpaths of straight and
 * cubic edges in the path's own coordinates: relative commands made absolute, smooth curves given their
 * reflected control points, quadratics raised to cubics, elliptical arcs split into cubics of at most
 * 90 degrees. Zero-length segments are dropped.
 */
final class SvgPathBuilder implements PathHandler {
    /** One subpath: its edges in order and whether it was closed. */
    static final class Subpath {
        final List<Edge> edges = new ArrayList<>();
        boolean closed;
    }

    final List<Subpath> subpaths = new ArrayList<>();
    private Subpath current;
    private double cx, cy, sx, sy;
    /** reflection sources for S and T: the last cubic's second control point, the last quadratic's control */
    private double lcx, lcy, lqx, lqy;
    private boolean lastCubic, lastQuad;

    @Override public void startPath() { }

    @Override public void endPath() { }

    @Override
    public void movetoRel(float x, float y) {
        movetoAbs((float) (cx + x), (float) (cy + y));
    }

    @Override
    public void movetoAbs(float x, float y) {
        current = new Subpath();
        subpaths.add(current);
        cx = sx = x;
        cy = sy = y;
        lastCubic = lastQuad = false;
    }

    @Override
    public void closePath() {
        if (current == null) return;
        if (Math.hypot(cx - sx, cy - sy) > 0) line(sx, sy);
        current.closed = true;
        cx = sx;
        cy = sy;
        lastCubic = lastQuad = false;
        // a command after z starts a new subpath at the same point
        Subpath next = new Subpath();
        subpaths.add(next);
        current = next;
    }

    @Override public void linetoRel(float x, float y) { line(cx + x, cy + y); }
    @Override public void linetoAbs(float x, float y) { line(x, y); }
    @Override public void linetoHorizontalRel(float x) { line(cx + x, cy); }
    @Override public void linetoHorizontalAbs(float x) { line(x, cy); }
    @Override public void linetoVerticalRel(float y) { line(cx, cy + y); }
    @Override public void linetoVerticalAbs(float y) { line(cx, y); }

    @Override
    public void curvetoCubicRel(float x1, float y1, float x2, float y2, float x, float y) {
        cubic(cx + x1, cy + y1, cx + x2, cy + y2, cx + x, cy + y);
    }

    @Override
    public void curvetoCubicAbs(float x1, float y1, float x2, float y2, float x, float y) {
        cubic(x1, y1, x2, y2, x, y);
    }

    @Override
    public void curvetoCubicSmoothRel(float x2, float y2, float x, float y) {
        curvetoCubicSmoothAbs((float) (cx + x2), (float) (cy + y2), (float) (cx + x), (float) (cy + y));
    }

    @Override
    public void curvetoCubicSmoothAbs(float x2, float y2, float x, float y) {
        double x1 = lastCubic ? 2 * cx - lcx : cx, y1 = lastCubic ? 2 * cy - lcy : cy;
        cubic(x1, y1, x2, y2, x, y);
    }

    @Override
    public void curvetoQuadraticRel(float x1, float y1, float x, float y) {
        quad(cx + x1, cy + y1, cx + x, cy + y);
    }

    @Override
    public void curvetoQuadraticAbs(float x1, float y1, float x, float y) {
        quad(x1, y1, x, y);
    }

    @Override
    public void curvetoQuadraticSmoothRel(float x, float y) {
        curvetoQuadraticSmoothAbs((float) (cx + x), (float) (cy + y));
    }

    @Override
    public void curvetoQuadraticSmoothAbs(float x, float y) {
        double qx = lastQuad ? 2 * cx - lqx : cx, qy = lastQuad ? 2 * cy - lqy : cy;
        quad(qx, qy, x, y);
    }

    @Override
    public void arcRel(float rx, float ry, float phi, boolean large, boolean sweep, float x, float y) {
        arc(rx, ry, phi, large, sweep, cx + x, cy + y);
    }

    @Override
    public void arcAbs(float rx, float ry, float phi, boolean large, boolean sweep, float x, float y) {
        arc(rx, ry, phi, large, sweep, x, y);
    }

    private Subpath open() {
        if (current == null) throw new org.apache.batik.parser.ParseException("path data must start with a moveto", -1, -1);
        return current;
    }

    private void line(double x, double y) {
        Subpath s = open();
        if (Math.hypot(x - cx, y - cy) > 0) s.edges.add(Edge.line(cx, cy, x, y));
        cx = x;
        cy = y;
        lastCubic = lastQuad = false;
    }

    private void cubic(double x1, double y1, double x2, double y2, double x, double y) {
        Subpath s = open();
        boolean degenerate = x == cx && y == cy && x1 == cx && y1 == cy && x2 == cx && y2 == cy;
        if (!degenerate) s.edges.add(Edge.cubic(cx, cy, x1, y1, x2, y2, x, y));
        cx = x;
        cy = y;
        lcx = x2;
        lcy = y2;
        lastCubic = true;
        lastQuad = false;
    }

    private void quad(double qx, double qy, double x, double y) {
        Subpath s = open();
        if (!(x == cx && y == cy && qx == cx && qy == cy)) s.edges.add(Edge.quadratic(cx, cy, qx, qy, x, y));
        cx = x;
        cy = y;
        lqx = qx;
        lqy = qy;
        lastQuad = true;
        lastCubic = false;
    }

    private void arc(double rx, double ry, double phiDeg, boolean large, boolean sweep, double x, double y) {
        Subpath s = open();
        if (x == cx && y == cy) return;
        if (rx == 0 || ry == 0) {
            line(x, y);
            return;
        }
        s.edges.addAll(ArcCubics.toCubics(cx, cy, rx, ry, phiDeg, large, sweep, x, y));
        cx = x;
        cy = y;
        lastCubic = lastQuad = false;
    }
}
