package dev.kitsuke.pattern;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;

/**
 * A closed piece outline: edges in order, each ending where the next one starts (the last ends at the
 * first's start). Vertex {@code i} is the start of edge {@code i}. Metres, in the piece's own frame.
 * Immutable; the editing methods return new outlines.
 */
public final class Outline {
    /** Largest gap allowed between the end of one edge and the start of the next, metres. */
    public static final double CLOSURE_TOLERANCE = 1e-6;

    private final List<Edge> edges;

    /**
     * @param edges at least one edge, closed in order (gaps up to {@link #CLOSURE_TOLERANCE} are closed
     *              by moving the next edge's start)
     * @throws IllegalArgumentException when the edges do not form a closed loop
     */
    public Outline(List<Edge> edges) {
        if (edges.isEmpty()) throw new IllegalArgumentException("an outline needs at least one edge");
        int n = edges.size();
        List<Edge> closed = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            Edge prev = edges.get((i + n - 1) % n), e = edges.get(i);
            double gap = Math.hypot(prev.x1() - e.x0(), prev.y1() - e.y0());
            if (gap > CLOSURE_TOLERANCE) {
                throw new IllegalArgumentException("edge " + i + " starts " + gap + " m away from the end of edge " + (i + n - 1) % n);
            }
            closed.add(gap == 0 ? e : e.withEnds(prev.x1(), prev.y1(), e.x1(), e.y1()));
        }
        this.edges = Collections.unmodifiableList(closed);
    }

    /**
     * A polygon outline of straight edges.
     *
     * @param xy #P*2 packed vertex coordinates, P >= 3, not repeating the first at the end
     * @return the outline
     */
    public static Outline polygon(double... xy) {
        if (xy.length < 6 || xy.length % 2 != 0) throw new IllegalArgumentException("a polygon needs at least 3 points as x, y pairs");
        int n = xy.length / 2;
        List<Edge> es = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            int j = (i + 1) % n;
            es.add(Edge.line(xy[2 * i], xy[2 * i + 1], xy[2 * j], xy[2 * j + 1]));
        }
        return new Outline(es);
    }

    /** @return the edges in order (unmodifiable) */
    public List<Edge> edges() { return edges; }

    /** @return the number of edges (and of vertices) */
    public int size() { return edges.size(); }

    /**
     * @param i edge index
     * @return edge i
     */
    public Edge edge(int i) { return edges.get(i); }

    /**
     * @param i vertex index
     * @return x of vertex i (the start of edge i)
     */
    public double vertexX(int i) { return edges.get(i).x0(); }

    /**
     * @param i vertex index
     * @return y of vertex i (the start of edge i)
     */
    public double vertexY(int i) { return edges.get(i).y0(); }

    /** @return the signed area in square metres, exact for the curves: positive when counter-clockwise */
    public double signedArea() {
        double a = 0;
        for (Edge e : edges) a += e.areaTerm();
        return a;
    }

    /** @return the enclosed area in square metres (absolute value of {@link #signedArea()}) */
    public double area() { return Math.abs(signedArea()); }

    /** @return true when the loop runs counter-clockwise (positive area) */
    public boolean isCounterClockwise() { return signedArea() > 0; }

    /** @return the perimeter in metres (sum of the edges' arc lengths) */
    public double perimeter() {
        double p = 0;
        for (Edge e : edges) p += e.length();
        return p;
    }

    /**
     * Points along the outline, each edge split into pieces of equal arc length no longer than
     * {@code maxSegment} (at least one piece per edge, {@code curveMin} per curve).
     *
     * @param maxSegment longest segment, metres, > 0
     * @param curveMin   fewest segments on a curved edge
     * @return #P*2 packed xy, the loop not closed (the first point is not repeated)
     */
    public double[] densify(double maxSegment, int curveMin) {
        double[] out = new double[16];
        int k = 0;
        double[] p = new double[2];
        for (Edge e : edges) {
            int n = Math.max(e.isCubic() ? curveMin : 1, (int) Math.ceil(e.length() / maxSegment - 1e-9));
            for (int j = 0; j < n; j++) {
                e.point(e.parameterAt((double) j / n), p);
                if (k + 2 > out.length) out = Arrays.copyOf(out, out.length * 2);
                out[k++] = p[0];
                out[k++] = p[1];
            }
        }
        return Arrays.copyOf(out, k);
    }

    /**
     * This outline as a JTS polygon, densified as in {@link #densify(double, int)}.
     *
     * @param maxSegment longest segment, metres
     * @param factory    the geometry factory
     * @return the polygon (possibly invalid: check with {@link OutlineValidator})
     */
    public Polygon toPolygon(double maxSegment, GeometryFactory factory) {
        return ring(densify(maxSegment, 16), factory);
    }

    static Polygon ring(double[] xy, GeometryFactory factory) {
        int n = xy.length / 2;
        Coordinate[] c = new Coordinate[n + 1];
        for (int i = 0; i < n; i++) c[i] = new Coordinate(xy[2 * i], xy[2 * i + 1]);
        c[n] = c[0].copy();
        if (n < 3) return factory.createPolygon();
        return factory.createPolygon(c);
    }

    /**
     * This outline with vertex i moved; the control points next to it move with it.
     *
     * @param i vertex index
     * @param x new x
     * @param y new y
     * @return the new outline
     */
    public Outline withVertex(int i, double x, double y) {
        int n = edges.size();
        List<Edge> es = new ArrayList<>(edges);
        int prev = (i + n - 1) % n;
        Edge e = es.get(i);
        if (n == 1) {
            es.set(0, e.withEnds(x, y, x, y));
        } else {
            Edge p = es.get(prev);
            es.set(prev, p.withEnds(p.x0(), p.y0(), x, y));
            es.set(i, e.withEnds(x, y, e.x1(), e.y1()));
        }
        return new Outline(es);
    }

    /**
     * This outline with a new vertex on edge i at parameter t; the edge is split in two of the same shape.
     * Edges after i shift their index by one.
     *
     * @param i edge index
     * @param t curve parameter in (0, 1)
     * @return the new outline with size() + 1 edges
     */
    public Outline withVertexInserted(int i, double t) {
        List<Edge> es = new ArrayList<>(edges);
        Edge[] parts = es.get(i).split(t);
        es.set(i, parts[0]);
        es.add(i + 1, parts[1]);
        return new Outline(es);
    }

    /**
     * This outline without vertex i: edges i - 1 and i merge into one (a curve when either was curved,
     * keeping the outer control points).
     *
     * @param i vertex index
     * @return the new outline with size() - 1 edges
     * @throws IllegalArgumentException when fewer than two edges would remain
     */
    public Outline withVertexRemoved(int i) {
        int n = edges.size();
        if (n <= 2) throw new IllegalArgumentException("an outline keeps at least two edges");
        int prev = (i + n - 1) % n;
        Edge a = edges.get(prev), b = edges.get(i);
        Edge merged = a.isCubic() || b.isCubic()
                ? Edge.cubic(a.x0(), a.y0(), a.c1x(), a.c1y(), b.c2x(), b.c2y(), b.x1(), b.y1())
                : Edge.line(a.x0(), a.y0(), b.x1(), b.y1());
        List<Edge> es = new ArrayList<>(edges);
        es.set(prev, merged);
        es.remove(i);
        return new Outline(es);
    }

    /**
     * This outline under a 2x3 affine map (see {@link Edge#transformed(double[])}). A mirroring map keeps
     * the edge order, so it turns the loop's direction.
     *
     * @param m 6 doubles, row-major 2x3 affine
     * @return the mapped outline
     */
    public Outline transformed(double[] m) {
        List<Edge> es = new ArrayList<>(edges.size());
        for (Edge e : edges) es.add(e.transformed(m));
        return new Outline(es);
    }

    /**
     * The same loop run the other way. Edge {@code i} of the result is edge {@code size() - 1 - i} reversed.
     *
     * @return the reversed outline
     */
    public Outline reversed() {
        List<Edge> es = new ArrayList<>(edges.size());
        for (int i = edges.size() - 1; i >= 0; i--) es.add(edges.get(i).reversed());
        return new Outline(es);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Outline && ((Outline) o).edges.equals(edges);
    }

    @Override
    public int hashCode() {
        return edges.hashCode();
    }
}
