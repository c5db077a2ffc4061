package dev.kitsuke.pattern.io;

import dev.kitsuke.pattern.Edge;
import java.util.ArrayList;
import java.util.List;

/**
 * Elliptical arcs in SVG's endpoint form as cubic Bezier edges of at most 90 degrees each (SVG 1.1
 * implementation notes F.6.5 and F.6.6: radii scaled up when too small). The sweep flag picks the
 * direction of increasing angle; GarmentCode's circle edges use the same form.
 */
final class ArcCubics {
    private ArcCubics() {
    }

    /**
     * @param x0     start x
     * @param y0     start y
     * @param rx     x radius (its sign is ignored), > 0
     * @param ry     y radius, > 0
     * @param phiDeg rotation of the ellipse's x axis, degrees
     * @param large  the large-arc flag
     * @param sweep  the sweep flag (true: angle increases from start to end)
     * @param x      end x
     * @param y      end y
     * @return 1 to 4 cubic edges from (x0, y0) to exactly (x, y)
     */
    static List<Edge> toCubics(double x0, double y0, double rx, double ry, double phiDeg, boolean large, boolean sweep, double x, double y) {
        rx = Math.abs(rx);
        ry = Math.abs(ry);
        double phi = Math.toRadians(phiDeg), cos = Math.cos(phi), sin = Math.sin(phi);
        double dx = (x0 - x) / 2, dy = (y0 - y) / 2;
        double x1p = cos * dx + sin * dy, y1p = -sin * dx + cos * dy;
        double lambda = x1p * x1p / (rx * rx) + y1p * y1p / (ry * ry);
        if (lambda > 1) {
            double r = Math.sqrt(lambda);
            rx *= r;
            ry *= r;
        }
        double num = rx * rx * ry * ry - rx * rx * y1p * y1p - ry * ry * x1p * x1p;
        double den = rx * rx * y1p * y1p + ry * ry * x1p * x1p;
        double co = Math.sqrt(Math.max(0, num / den)) * (large == sweep ? -1 : 1);
        double cxp = co * rx * y1p / ry, cyp = -co * ry * x1p / rx;
        double ocx = cos * cxp - sin * cyp + (x0 + x) / 2, ocy = sin * cxp + cos * cyp + (y0 + y) / 2;
        double t1 = Math.atan2((y1p - cyp) / ry, (x1p - cxp) / rx);
        double t2 = Math.atan2((-y1p - cyp) / ry, (-x1p - cxp) / rx);
        double dt = t2 - t1;
        if (sweep && dt < 0) dt += 2 * Math.PI;
        if (!sweep && dt > 0) dt -= 2 * Math.PI;
        int n = Math.max(1, (int) Math.ceil(Math.abs(dt) / (Math.PI / 2) - 1e-9));
        double step = dt / n, k = 4.0 / 3 * Math.tan(step / 4);
        List<Edge> out = new ArrayList<>(n);
        double a = t1, px = x0, py = y0;
        for (int i = 0; i < n; i++) {
            double b = a + step;
            double ca = Math.cos(a), sa = Math.sin(a), cb = Math.cos(b), sb = Math.sin(b);
            // unit-circle cubic for [a, b], scaled by the radii, rotated by phi, moved to the centre
            double[] ux = {ca - k * sa, cb + k * sb, cb}, uy = {sa + k * ca, sb - k * cb, sb};
            double[] wx = new double[3], wy = new double[3];
            for (int j = 0; j < 3; j++) {
                wx[j] = ocx + cos * rx * ux[j] - sin * ry * uy[j];
                wy[j] = ocy + sin * rx * ux[j] + cos * ry * uy[j];
            }
            if (i == n - 1) {
                wx[2] = x;
                wy[2] = y;
            }
            out.add(Edge.cubic(px, py, wx[0], wy[0], wx[1], wy[1], wx[2], wy[2]));
            px = wx[2];
            py = wy[2];
            a = b;
        }
        return out;
    }
}
