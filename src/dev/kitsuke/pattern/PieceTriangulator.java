package dev.kitsuke.pattern;

import java.util.Arrays;
import java.util.Collection;
import java.util.Random;
import org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Location;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.geom.Envelope;
import org.locationtech.jts.triangulate.IncrementalDelaunayTriangulator;
import org.locationtech.jts.triangulate.quadedge.LocateFailureException;
import org.locationtech.jts.triangulate.quadedge.QuadEdge;
import org.locationtech.jts.triangulate.quadedge.QuadEdgeSubdivision;
import org.locationtech.jts.triangulate.quadedge.Vertex;

/**
 * Triangulates one sampled piece: JTS Delaunay (the incremental triangulator behind
 * {@code DelaunayTriangulationBuilder}, fed vertices that carry their index) over the boundary points plus a triangular lattice of
 * Steiner points with spacing s, kept at least 0.5 s inside the boundary; triangles whose centroid lies
 * inside the boundary are kept. With boundary segments no longer than s, every boundary segment is a
 * Gabriel edge and so appears in the triangulation: the kept triangles tile the sampled polygon.
 */
final class PieceTriangulator {
    /** Points: #V*2 packed xy, the boundary points first (in their order), then the lattice points. */
    final double[] xy;
    /** #F*3 indices into xy, counter-clockwise in the piece frame (or clockwise when asked). */
    final int[] tri;

    private PieceTriangulator(double[] xy, int[] tri) {
        this.xy = xy;
        this.tri = tri;
    }

    /** A Delaunay vertex that knows its index in the point array. */
    private static final class IndexedVertex extends Vertex {
        final int index;

        IndexedVertex(double x, double y, int index) {
            super(x, y);
            this.index = index;
        }
    }

    static PieceTriangulator triangulate(double[] boundary, double s, boolean clockwise, GeometryFactory gf) {
        int nb = boundary.length / 2;
        Polygon poly = Outline.ring(boundary, gf);
        // lattice rows h = s sqrt(3)/2 apart, odd rows shifted by s/2, inside the 0.5 s inset
        Geometry inset = poly.buffer(-0.5 * s);
        double[] pts = Arrays.copyOf(boundary, boundary.length + 64);
        int n = nb;
        if (!inset.isEmpty()) {
            IndexedPointInAreaLocator in = new IndexedPointInAreaLocator(inset);
            var env = poly.getEnvelopeInternal();
            double h = s * Math.sqrt(3) / 2;
            Coordinate c = new Coordinate();
            int rows = (int) Math.ceil(env.getHeight() / h) + 1;
            int cols = (int) Math.ceil(env.getWidth() / s) + 2;
            for (int r = 0; r < rows; r++) {
                c.y = env.getMinY() + r * h;
                double x0 = env.getMinX() + ((r & 1) == 1 ? 0.5 * s : 0);
                for (int k = 0; k < cols; k++) {
                    c.x = x0 + k * s;
                    if (in.locate(c) == Location.EXTERIOR) continue;
                    if (2 * n + 2 > pts.length) pts = Arrays.copyOf(pts, pts.length * 2);
                    pts[2 * n] = c.x;
                    pts[2 * n + 1] = c.y;
                    n++;
                }
            }
        }
        pts = Arrays.copyOf(pts, 2 * n);
        QuadEdgeSubdivision sub = delaunay(pts, n, s);
        // keep triangles with their centroid inside, wound as asked
        IndexedPointInAreaLocator inside = new IndexedPointInAreaLocator(poly);
        // each triangle once: from its edge leaving its smallest vertex index (no visited-set hashing)
        @SuppressWarnings("unchecked")
        Collection<QuadEdge> edges = sub.getEdges();
        int[] tri = new int[2 * n * 3];
        int count = 0;
        Coordinate centroid = new Coordinate();
        for (QuadEdge q : edges) {
            for (int side = 0; side < 2; side++) {
                QuadEdge e = side == 0 ? q : q.sym();
                QuadEdge e1 = e.lNext(), e2 = e1.lNext();
                if (e2.lNext() != e) continue;
                if (!(e.orig() instanceof IndexedVertex) || !(e1.orig() instanceof IndexedVertex) || !(e2.orig() instanceof IndexedVertex)) continue;
                int i0 = ((IndexedVertex) e.orig()).index, i1 = ((IndexedVertex) e1.orig()).index, i2 = ((IndexedVertex) e2.orig()).index;
                if (i0 > i1 || i0 > i2) continue;
                double ax = pts[2 * i0], ay = pts[2 * i0 + 1];
                double area2 = (pts[2 * i1] - ax) * (pts[2 * i2 + 1] - ay) - (pts[2 * i2] - ax) * (pts[2 * i1 + 1] - ay);
                // skip slivers of collinear boundary points
                if (Math.abs(area2) < 1e-12 * s * s) continue;
                centroid.x = (ax + pts[2 * i1] + pts[2 * i2]) / 3;
                centroid.y = (ay + pts[2 * i1 + 1] + pts[2 * i2 + 1]) / 3;
                if (inside.locate(centroid) != Location.INTERIOR) continue;
                boolean ccw = area2 > 0;
                if (count + 3 > tri.length) tri = Arrays.copyOf(tri, tri.length * 2);
                tri[count] = i0;
                tri[count + 1] = ccw != clockwise ? i1 : i2;
                tri[count + 2] = ccw != clockwise ? i2 : i1;
                count += 3;
            }
        }
        return new PieceTriangulator(pts, Arrays.copyOf(tri, count));
    }

    /**
     * Delaunay over the points: inserted in (x, y) order as JTS's builder does, vertices carrying their
     * index. JTS's walking point location can cycle on near-degenerate sites (locationtech/jts#1121); then
     * it runs again on sites moved by a fixed pseudo-random amount of at most {@code jitter} times the
     * edge length, growing tenfold per try (the output keeps the exact points).
     */
    private static QuadEdgeSubdivision delaunay(double[] pts, int n, double s) {
        Integer[] order = new Integer[n];
        for (int i = 0; i < n; i++) order[i] = i;
        Arrays.sort(order, (i, j) -> pts[2 * i] != pts[2 * j] ? Double.compare(pts[2 * i], pts[2 * j]) : Double.compare(pts[2 * i + 1], pts[2 * j + 1]));
        Envelope env = new Envelope();
        for (int i = 0; i < n; i++) env.expandToInclude(pts[2 * i], pts[2 * i + 1]);
        double jitter = 0;
        for (int attempt = 0; ; attempt++) {
            Random r = new Random(0x6b697473756b65L);
            QuadEdgeSubdivision sub = new QuadEdgeSubdivision(env, 0);
            IncrementalDelaunayTriangulator dt = new IncrementalDelaunayTriangulator(sub);
            try {
                for (Integer i : order) {
                    double jx = jitter * s * (r.nextDouble() - 0.5), jy = jitter * s * (r.nextDouble() - 0.5);
                    dt.insertSite(new IndexedVertex(pts[2 * i] + jx, pts[2 * i + 1] + jy, i));
                }
                return sub;
            } catch (LocateFailureException e) {
                if (attempt == 4) throw e;
                jitter = jitter == 0 ? 1e-7 : jitter * 10;
            }
        }
    }
}
