package dev.kitsuke.pattern;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.locationtech.jts.algorithm.locate.IndexedPointInAreaLocator;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Location;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.triangulate.DelaunayTriangulationBuilder;
import org.locationtech.jts.triangulate.quadedge.QuadEdgeSubdivision;

/**
 * Triangulates one sampled piece: JTS Delaunay over the boundary points plus a triangular lattice of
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
        // Delaunay over all points; look indices up by coordinate
        List<Coordinate> sites = new ArrayList<>(n);
        Map<Coordinate, Integer> index = new HashMap<>(2 * n);
        for (int i = 0; i < n; i++) {
            Coordinate c = new Coordinate(pts[2 * i], pts[2 * i + 1]);
            if (index.putIfAbsent(c, i) == null) sites.add(c);
        }
        DelaunayTriangulationBuilder b = new DelaunayTriangulationBuilder();
        b.setSites(sites);
        QuadEdgeSubdivision sub = b.getSubdivision();
        @SuppressWarnings("unchecked")
        List<Coordinate[]> tris = sub.getTriangleCoordinates(false);
        IndexedPointInAreaLocator inside = new IndexedPointInAreaLocator(poly);
        int[] out = new int[tris.size() * 3];
        int f = 0;
        Coordinate centroid = new Coordinate();
        for (Coordinate[] t : tris) {
            int i0 = index.get(t[0]), i1 = index.get(t[1]), i2 = index.get(t[2]);
            double ax = pts[2 * i0], ay = pts[2 * i0 + 1];
            double area2 = (pts[2 * i1] - ax) * (pts[2 * i2 + 1] - ay) - (pts[2 * i2] - ax) * (pts[2 * i1 + 1] - ay);
            // skip slivers of collinear boundary points
            if (Math.abs(area2) < 1e-12 * s * s) continue;
            centroid.x = (ax + pts[2 * i1] + pts[2 * i2]) / 3;
            centroid.y = (ay + pts[2 * i1 + 1] + pts[2 * i2 + 1]) / 3;
            if (inside.locate(centroid) != Location.INTERIOR) continue;
            boolean ccw = area2 > 0;
            out[f++] = i0;
            out[f++] = ccw != clockwise ? i1 : i2;
            out[f++] = ccw != clockwise ? i2 : i1;
        }
        return new PieceTriangulator(pts, Arrays.copyOf(out, f));
    }
}
