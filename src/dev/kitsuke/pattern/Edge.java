package dev.kitsuke.pattern;

/**
 * One outline edge, from its start point to its end point (the start of the next edge): a straight
 * segment or a cubic Bezier curve with two control points. Coordinates in metres, in the piece's frame.
 * Immutable; the arc-length table of a curve is computed on first use.
 */
public final class Edge {
    private static final int TABLE = 64;
    /* 5-point Gauss-Legendre nodes and weights on [-1, 1] */
    private static final double[] GX = {0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
    private static final double[] GW = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891, 0.2369268850561891};

    private final double x0, y0, c1x, c1y, c2x, c2y, x1, y1;
    private final boolean cubic;
    /** cumulative arc length at t = k / TABLE, k = 0..TABLE; null until needed (curves only) */
    private volatile double[] arc;

    private Edge(double x0, double y0, double c1x, double c1y, double c2x, double c2y, double x1, double y1, boolean cubic) {
        double[] all = {x0, y0, c1x, c1y, c2x, c2y, x1, y1};
        for (double v : all) {
            if (!Double.isFinite(v)) throw new IllegalArgumentException("edge coordinate is not finite: " + v);
        }
        this.x0 = x0; this.y0 = y0; this.c1x = c1x; this.c1y = c1y;
        this.c2x = c2x; this.c2y = c2y; this.x1 = x1; this.y1 = y1;
        this.cubic = cubic;
    }

    /**
     * A straight edge.
     *
     * @param x0 start x
     * @param y0 start y
     * @param x1 end x
     * @param y1 end y
     * @return the edge
     */
    public static Edge line(double x0, double y0, double x1, double y1) {
        return new Edge(x0, y0, x0, y0, x1, y1, x1, y1, false);
    }

    /**
     * A cubic Bezier edge.
     *
     * @param x0  start x
     * @param y0  start y
     * @param c1x first control point x
     * @param c1y first control point y
     * @param c2x second control point x
     * @param c2y second control point y
     * @param x1  end x
     * @param y1  end y
     * @return the edge
     */
    public static Edge cubic(double x0, double y0, double c1x, double c1y, double c2x, double c2y, double x1, double y1) {
        return new Edge(x0, y0, c1x, c1y, c2x, c2y, x1, y1, true);
    }

    /**
     * A quadratic Bezier edge, raised exactly to a cubic.
     *
     * @param x0 start x
     * @param y0 start y
     * @param qx control point x
     * @param qy control point y
     * @param x1 end x
     * @param y1 end y
     * @return the cubic edge
     */
    public static Edge quadratic(double x0, double y0, double qx, double qy, double x1, double y1) {
        return cubic(x0, y0, x0 + 2.0 / 3 * (qx - x0), y0 + 2.0 / 3 * (qy - y0),
                x1 + 2.0 / 3 * (qx - x1), y1 + 2.0 / 3 * (qy - y1), x1, y1);
    }

    /** @return true for a cubic curve, false for a straight segment */
    public boolean isCubic() { return cubic; }
    /** @return start x */
    public double x0() { return x0; }
    /** @return start y */
    public double y0() { return y0; }
    /** @return first control point x (the start x for a straight edge) */
    public double c1x() { return c1x; }
    /** @return first control point y (the start y for a straight edge) */
    public double c1y() { return c1y; }
    /** @return second control point x (the end x for a straight edge) */
    public double c2x() { return c2x; }
    /** @return second control point y (the end y for a straight edge) */
    public double c2y() { return c2y; }
    /** @return end x */
    public double x1() { return x1; }
    /** @return end y */
    public double y1() { return y1; }

    /**
     * The point at curve parameter t.
     *
     * @param t    parameter in [0, 1]
     * @param dest 2 doubles, receives x and y
     * @return dest
     */
    public double[] point(double t, double[] dest) {
        if (!cubic) {
            dest[0] = x0 + (x1 - x0) * t;
            dest[1] = y0 + (y1 - y0) * t;
            return dest;
        }
        double u = 1 - t;
        double b0 = u * u * u, b1 = 3 * u * u * t, b2 = 3 * u * t * t, b3 = t * t * t;
        dest[0] = b0 * x0 + b1 * c1x + b2 * c2x + b3 * x1;
        dest[1] = b0 * y0 + b1 * c1y + b2 * c2y + b3 * y1;
        return dest;
    }

    /**
     * The derivative d(point)/dt at t.
     *
     * @param t    parameter in [0, 1]
     * @param dest 2 doubles, receives dx/dt and dy/dt
     * @return dest
     */
    public double[] derivative(double t, double[] dest) {
        if (!cubic) {
            dest[0] = x1 - x0;
            dest[1] = y1 - y0;
            return dest;
        }
        double u = 1 - t;
        double d0 = 3 * u * u, d1 = 6 * u * t, d2 = 3 * t * t;
        dest[0] = d0 * (c1x - x0) + d1 * (c2x - c1x) + d2 * (x1 - c2x);
        dest[1] = d0 * (c1y - y0) + d1 * (c2y - c1y) + d2 * (y1 - c2y);
        return dest;
    }

    private double speed(double t) {
        double u = 1 - t;
        double d0 = 3 * u * u, d1 = 6 * u * t, d2 = 3 * t * t;
        double dx = d0 * (c1x - x0) + d1 * (c2x - c1x) + d2 * (x1 - c2x);
        double dy = d0 * (c1y - y0) + d1 * (c2y - c1y) + d2 * (y1 - c2y);
        return Math.hypot(dx, dy);
    }

    private double lengthBetween(double ta, double tb) {
        double h = 0.5 * (tb - ta), m = 0.5 * (ta + tb), sum = 0;
        for (int i = 0; i < GX.length; i++) sum += GW[i] * speed(m + h * GX[i]);
        return sum * h;
    }

    private double[] arcTable() {
        double[] a = arc;
        if (a == null) {
            a = new double[TABLE + 1];
            for (int k = 0; k < TABLE; k++) a[k + 1] = a[k] + lengthBetween((double) k / TABLE, (double) (k + 1) / TABLE);
            arc = a;
        }
        return a;
    }

    /** @return the arc length in metres */
    public double length() {
        if (!cubic) return Math.hypot(x1 - x0, y1 - y0);
        return arcTable()[TABLE];
    }

    /**
     * The curve parameter at a fraction of the arc length (the inverse of the arc-length function).
     *
     * @param f fraction of the length in [0, 1]
     * @return t in [0, 1]
     */
    public double parameterAt(double f) {
        if (!cubic || f <= 0 || f >= 1) return Math.max(0, Math.min(1, f));
        double[] a = arcTable();
        double target = f * a[TABLE];
        int lo = 0, hi = TABLE;
        while (hi - lo > 1) {
            int mid = (lo + hi) >>> 1;
            if (a[mid] <= target) lo = mid; else hi = mid;
        }
        double ta = (double) lo / TABLE, tb = (double) hi / TABLE;
        double seg = a[hi] - a[lo];
        double t = seg > 0 ? ta + (tb - ta) * (target - a[lo]) / seg : ta;
        // Newton steps on s(t) = target within the bracket
        for (int it = 0; it < 4; it++) {
            double v = speed(t);
            if (v < 1e-12) break;
            double nt = t - (a[lo] + lengthBetween(ta, t) - target) / v;
            t = Math.max(ta, Math.min(tb, nt));
        }
        return t;
    }

    /**
     * The signed area contribution of this edge, the integral of (x dy - y dx) / 2 along it; the sum over a
     * closed outline is its signed area (positive when counter-clockwise). Exact for cubics (3-point Gauss).
     *
     * @return the contribution in square metres
     */
    public double areaTerm() {
        if (!cubic) return 0.5 * (x0 * y1 - x1 * y0);
        double[] p = new double[2], d = new double[2];
        double[] gx = {-0.7745966692414834, 0, 0.7745966692414834};
        double[] gw = {5.0 / 9, 8.0 / 9, 5.0 / 9};
        double sum = 0;
        for (int i = 0; i < 3; i++) {
            double t = 0.5 + 0.5 * gx[i];
            point(t, p);
            derivative(t, d);
            sum += gw[i] * (p[0] * d[1] - p[1] * d[0]);
        }
        return 0.25 * sum;
    }

    /** @return the same curve run from end to start */
    public Edge reversed() {
        return new Edge(x1, y1, c2x, c2y, c1x, c1y, x0, y0, cubic);
    }

    /**
     * The two halves of this edge split at parameter t (de Casteljau), each of the same kind.
     *
     * @param t parameter in (0, 1)
     * @return {first part, second part}
     */
    public Edge[] split(double t) {
        double[] p = point(t, new double[2]);
        if (!cubic) return new Edge[] {line(x0, y0, p[0], p[1]), line(p[0], p[1], x1, y1)};
        double ax = lerp(x0, c1x, t), ay = lerp(y0, c1y, t);
        double bx = lerp(c1x, c2x, t), by = lerp(c1y, c2y, t);
        double cx = lerp(c2x, x1, t), cy = lerp(c2y, y1, t);
        double abx = lerp(ax, bx, t), aby = lerp(ay, by, t);
        double bcx = lerp(bx, cx, t), bcy = lerp(by, cy, t);
        return new Edge[] {cubic(x0, y0, ax, ay, abx, aby, p[0], p[1]), cubic(p[0], p[1], bcx, bcy, cx, cy, x1, y1)};
    }

    private static double lerp(double a, double b, double t) {
        return a + (b - a) * t;
    }

    /**
     * This edge under the 2x3 affine map {@code x' = m[0] x + m[1] y + m[2]; y' = m[3] x + m[4] y + m[5]}.
     * A Bezier curve maps exactly by mapping its control points.
     *
     * @param m 6 doubles, row-major 2x3 affine
     * @return the mapped edge
     */
    public Edge transformed(double[] m) {
        return new Edge(m[0] * x0 + m[1] * y0 + m[2], m[3] * x0 + m[4] * y0 + m[5],
                m[0] * c1x + m[1] * c1y + m[2], m[3] * c1x + m[4] * c1y + m[5],
                m[0] * c2x + m[1] * c2y + m[2], m[3] * c2x + m[4] * c2y + m[5],
                m[0] * x1 + m[1] * y1 + m[2], m[3] * x1 + m[4] * y1 + m[5], cubic);
    }

    /**
     * This edge with its start and end moved; a curve's control points move with their end points,
     * as in common drawing editors.
     *
     * @param nx0 new start x
     * @param ny0 new start y
     * @param nx1 new end x
     * @param ny1 new end y
     * @return the moved edge
     */
    public Edge withEnds(double nx0, double ny0, double nx1, double ny1) {
        return new Edge(nx0, ny0, c1x + nx0 - x0, c1y + ny0 - y0, c2x + nx1 - x1, c2y + ny1 - y1, nx1, ny1, cubic);
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof Edge)) return false;
        Edge e = (Edge) o;
        return cubic == e.cubic && x0 == e.x0 && y0 == e.y0 && c1x == e.c1x && c1y == e.c1y
                && c2x == e.c2x && c2y == e.c2y && x1 == e.x1 && y1 == e.y1;
    }

    @Override
    public int hashCode() {
        return java.util.Arrays.hashCode(new double[] {x0, y0, c1x, c1y, c2x, c2y, x1, y1}) * 2 + (cubic ? 1 : 0);
    }

    @Override
    public String toString() {
        return cubic ? String.format("C(%g,%g %g,%g %g,%g %g,%g)", x0, y0, c1x, c1y, c2x, c2y, x1, y1)
                : String.format("L(%g,%g %g,%g)", x0, y0, x1, y1);
    }
}
