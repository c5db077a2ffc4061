package dev.kitsuke.reproduce;

import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.Stroke2D;

/**
 * How closely a dressed garment follows its strokes (Fig. 2, 3): the points of a pattern stroke,
 * found in the cloth through the triangle of their piece that holds them, against the body stroke.
 */
public final class StrokeFidelity {
    private StrokeFidelity() {
    }

    /**
     * @param mesh       the garment's meshed pattern
     * @param pos        #V*3 the garment's positions
     * @param stroke     a pattern stroke, in its piece's frame
     * @param bodyStroke #P*3 the body stroke it was paired with, metres
     * @return the mean distance from the stroke's points on the cloth to the body stroke polyline,
     *         metres; NaN when no point of the stroke lies in a triangle of its piece
     */
    public static double meanDistance(PatternMesh mesh, float[] pos, Stroke2D stroke, float[] bodyStroke) {
        float[] p = stroke.points();
        double sum = 0;
        int n = 0;
        float[] at = new float[3];
        for (int i = 0; i < p.length; i += 2) {
            if (!onCloth(mesh, pos, stroke.piece(), p[i], p[i + 1], at)) continue;
            sum += toPolyline(at, bodyStroke);
            n++;
        }
        return n > 0 ? sum / n : Double.NaN;
    }

    /** The cloth point at rest coordinates (u, v) of a piece, when a triangle of the piece holds them. */
    static boolean onCloth(PatternMesh mesh, float[] pos, int piece, float u, float v, float[] dest) {
        float[] c = mesh.cornerUv();
        int[] tri = mesh.tri();
        for (int f = mesh.pieceTriangleStart(piece); f < mesh.pieceTriangleStart(piece + 1); f++) {
            double ax = c[6 * f], ay = c[6 * f + 1], bx = c[6 * f + 2], by = c[6 * f + 3], cx = c[6 * f + 4], cy = c[6 * f + 5];
            double d = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
            if (d == 0) continue;
            double b1 = ((u - ax) * (cy - ay) - (cx - ax) * (v - ay)) / d;
            double b2 = ((bx - ax) * (v - ay) - (u - ax) * (by - ay)) / d;
            double b0 = 1 - b1 - b2;
            if (b0 < -1e-6 || b1 < -1e-6 || b2 < -1e-6) continue;
            int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], e = 3 * tri[3 * f + 2];
            for (int k = 0; k < 3; k++) dest[k] = (float) (b0 * pos[a + k] + b1 * pos[b + k] + b2 * pos[e + k]);
            return true;
        }
        return false;
    }

    /** Distance from a point to a polyline (#P*3). */
    static double toPolyline(float[] q, float[] line) {
        double best = Double.POSITIVE_INFINITY;
        for (int i = 0; i + 5 < line.length; i += 3) {
            double ex = line[i + 3] - line[i], ey = line[i + 4] - line[i + 1], ez = line[i + 5] - line[i + 2];
            double wx = q[0] - line[i], wy = q[1] - line[i + 1], wz = q[2] - line[i + 2];
            double ll = ex * ex + ey * ey + ez * ez;
            double t = ll > 0 ? Math.max(0, Math.min(1, (wx * ex + wy * ey + wz * ez) / ll)) : 0;
            double dx = wx - t * ex, dy = wy - t * ey, dz = wz - t * ez;
            best = Math.min(best, Math.sqrt(dx * dx + dy * dy + dz * dz));
        }
        return best;
    }
}
