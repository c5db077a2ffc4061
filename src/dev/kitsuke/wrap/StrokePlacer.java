package dev.kitsuke.wrap;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.Stroke2D;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.LineString;
import org.locationtech.jts.linearref.LengthIndexedLine;

/**
 * Places the triangles under a pattern stroke along its body stroke (PAPER.md A1 step 2).
 * <p>
 * A pattern point at arc length s and signed offset t from the 2D stroke goes to the body point at
 * arc length s of the 3D stroke, offset by t perpendicular to the stroke in the surface's tangent
 * plane, then onto the surface at the cloth offset. Arc length is kept, not rescaled, so the band is
 * placed unstretched; where one stroke is longer than the other, the band ends with the shorter. The pattern's left side (seen
 * from the piece's front) maps to the body stroke's left side seen from outside, so the front faces out.
 */
public final class StrokePlacer {
    private static final GeometryFactory GEOMETRY = new GeometryFactory();

    private StrokePlacer() {
    }

    /**
     * Places the band of triangles under one stroke pair. Vertices placed by an earlier pair keep their
     * place.
     *
     * @param mesh         the meshed pattern
     * @param stroke       the pattern stroke (piece frame, metres)
     * @param onBody       the body stroke paired with it
     * @param body         the body
     * @param band         half-width of the band of triangles taken under the stroke (metres)
     * @param offset       cloth offset from the surface (metres)
     * @param pos          #V*3, receives the positions of placed vertices
     * @param placedVertex #V, set for placed vertices
     * @param placedTri    #F, set for placed triangles
     * @return the number of triangles this pair placed
     */
    public static int place(PatternMesh mesh, Stroke2D stroke, BodyStroke onBody, Body body, double band, double offset,
                            float[] pos, boolean[] placedVertex, boolean[] placedTri) {
        Coordinate[] pts = new Coordinate[stroke.pointCount()];
        for (int i = 0; i < pts.length; i++) pts[i] = new Coordinate(stroke.x(i), stroke.y(i));
        LineString line = GEOMETRY.createLineString(pts);
        LengthIndexedLine indexed = new LengthIndexedLine(line);
        double length2 = line.getLength();
        double length3 = onBody.length();
        int piece = stroke.piece();
        int[] tri = mesh.tri();
        float[] uv = mesh.cornerUv();
        int from = mesh.pieceTriangleStart(piece), to = mesh.pieceTriangleStart(piece + 1);
        double[] st = new double[2];
        float[] frame = new float[9];
        SurfacePoint sp = new SurfacePoint();
        int placed = 0;
        for (int f = from; f < to; f++) {
            if (placedTri[f]) continue;
            // the sign of the rest area says which way the piece's front faces in its own frame
            double front = Math.signum(mesh.restSignedArea(f));
            boolean inBand = true;
            for (int k = 0; k < 3 && inBand; k++) {
                inBand = offsetFrom(indexed, length2, uv[6 * f + 2 * k], uv[6 * f + 2 * k + 1], front, st) <= band && st[0] <= length3;
            }
            if (!inBand) continue;
            for (int k = 0; k < 3; k++) {
                int v = tri[3 * f + k];
                if (placedVertex[v]) continue;
                offsetFrom(indexed, length2, uv[6 * f + 2 * k], uv[6 * f + 2 * k + 1], front, st);
                onBody.frame(st[0], frame);
                // binormal = normal x tangent: the stroke's left seen from outside
                double bx = frame[7] * frame[5] - frame[8] * frame[4];
                double by = frame[8] * frame[3] - frame[6] * frame[5];
                double bz = frame[6] * frame[4] - frame[7] * frame[3];
                double t = st[1];
                body.nearest((float) (frame[0] + t * bx), (float) (frame[1] + t * by), (float) (frame[2] + t * bz), sp);
                pos[3 * v] = (float) (sp.x + offset * sp.nx);
                pos[3 * v + 1] = (float) (sp.y + offset * sp.ny);
                pos[3 * v + 2] = (float) (sp.z + offset * sp.nz);
                placedVertex[v] = true;
            }
            placedTri[f] = true;
            placed++;
        }
        return placed;
    }

    /**
     * The arc length of the nearest point on the stroke and the signed offset from it (positive to
     * the left, seen from the front).
     *
     * @return the distance from the stroke, or +inf when the point lies beyond one of its ends
     */
    private static double offsetFrom(LengthIndexedLine line, double length, double x, double y, double front, double[] dest) {
        Coordinate p = new Coordinate(x, y);
        double s = line.project(p);
        Coordinate c = line.extractPoint(s);
        double ds = Math.min(length * 1e-3, 1e-4);
        Coordinate a = line.extractPoint(Math.max(0, s - ds));
        Coordinate b = line.extractPoint(Math.min(length, s + ds));
        double tx = b.x - a.x, ty = b.y - a.y;
        double tl = Math.hypot(tx, ty);
        double px = x - c.x, py = y - c.y;
        double dist = Math.hypot(px, py);
        dest[0] = s;
        dest[1] = tl > 0 ? front * (tx * py - ty * px) / tl : 0;
        // beyond an end, the nearest point is the end itself and the offset is not perpendicular
        boolean beyond = (s <= 0 || s >= length) && Math.abs(Math.abs(dest[1]) - dist) > 1e-3 * Math.max(dist, 1e-6);
        return beyond ? Double.POSITIVE_INFINITY : dist;
    }
}
