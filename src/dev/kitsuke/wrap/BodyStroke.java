package dev.kitsuke.wrap;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import java.util.Arrays;

/**
 * A stroke on the body surface: a polyline resampled by arc length, every sample on the surface,
 * with the outward surface normal there. Immutable.
 * <ul>
 * <li>{@code pos}: #P*3 samples on the surface</li>
 * <li>{@code normal}: #P*3 outward unit normals at the samples</li>
 * <li>{@code arc}: #P cumulative arc length, {@code arc[0] = 0}</li>
 * </ul>
 */
public final class BodyStroke {
    private final float[] pos;
    private final float[] normal;
    private final double[] arc;

    private BodyStroke(float[] pos, float[] normal, double[] arc) {
        this.pos = pos;
        this.normal = normal;
        this.arc = arc;
    }

    /**
     * Takes raw points (for example ray hits under the cursor) to the body surface and resamples them.
     *
     * @param body    the body
     * @param points  #Q*3 raw points, in order (Q &gt;= 2)
     * @param spacing the arc-length spacing of the samples (metres, &gt; 0)
     * @param dest    receives, for each raw point, its distance to the surface (#Q), or null
     * @return the stroke on the surface
     * @throws IllegalArgumentException when fewer than two points are given or they are all at one place
     */
    public static BodyStroke onSurface(Body body, float[] points, double spacing, float[] dest) {
        int q = points.length / 3;
        if (q < 2) throw new IllegalArgumentException("a stroke needs at least 2 points");
        SurfacePoint sp = new SurfacePoint();
        float[] raw = new float[q * 3];
        int n = 0;
        for (int i = 0; i < q; i++) {
            body.nearest(points[3 * i], points[3 * i + 1], points[3 * i + 2], sp);
            if (dest != null) dest[i] = sp.distance;
            // drop repeated points so the polyline has no zero-length segments
            if (n > 0 && sp.x == raw[3 * n - 3] && sp.y == raw[3 * n - 2] && sp.z == raw[3 * n - 1]) continue;
            raw[3 * n] = sp.x;
            raw[3 * n + 1] = sp.y;
            raw[3 * n + 2] = sp.z;
            n++;
        }
        if (n < 2) throw new IllegalArgumentException("a stroke's points all fall on one surface point");
        double[] rawArc = new double[n];
        for (int i = 1; i < n; i++) rawArc[i] = rawArc[i - 1] + dist(raw, i - 1, i);
        double length = rawArc[n - 1];
        int samples = Math.max(2, (int) Math.ceil(length / spacing) + 1);
        float[] pos = new float[samples * 3];
        float[] nrm = new float[samples * 3];
        double[] arc = new double[samples];
        int seg = 0;
        for (int s = 0; s < samples; s++) {
            double at = length * s / (samples - 1);
            while (seg < n - 2 && rawArc[seg + 1] < at) seg++;
            double span = rawArc[seg + 1] - rawArc[seg];
            double t = span > 0 ? (at - rawArc[seg]) / span : 0;
            float x = lerp(raw, seg, t, 0), y = lerp(raw, seg, t, 1), z = lerp(raw, seg, t, 2);
            // a chord between two surface points can cut into the body: take it back to the surface
            body.nearest(x, y, z, sp);
            pos[3 * s] = sp.x;
            pos[3 * s + 1] = sp.y;
            pos[3 * s + 2] = sp.z;
            nrm[3 * s] = sp.nx;
            nrm[3 * s + 1] = sp.ny;
            nrm[3 * s + 2] = sp.nz;
        }
        for (int s = 1; s < samples; s++) arc[s] = arc[s - 1] + dist(pos, s - 1, s);
        return new BodyStroke(pos, nrm, arc);
    }

    private static float lerp(float[] p, int i, double t, int k) {
        return (float) (p[3 * i + k] + t * (p[3 * i + 3 + k] - p[3 * i + k]));
    }

    private static double dist(float[] p, int i, int j) {
        double dx = p[3 * i] - p[3 * j], dy = p[3 * i + 1] - p[3 * j + 1], dz = p[3 * i + 2] - p[3 * j + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /** @return the arc length (metres) */
    public double length() {
        return arc[arc.length - 1];
    }

    /** @return the number of samples */
    public int sampleCount() {
        return arc.length;
    }

    /** @return a copy of the samples, #P*3 */
    public float[] samples() {
        return pos.clone();
    }

    /**
     * The frame of the stroke at arc length {@code s} (clamped to the stroke): the point, the unit
     * tangent, and the unit outward normal made perpendicular to the tangent.
     *
     * @param s    arc length (metres)
     * @param dest 9 floats: point xyz, tangent xyz, normal xyz
     * @return dest
     */
    public float[] frame(double s, float[] dest) {
        int n = arc.length;
        double at = Math.max(0, Math.min(length(), s));
        int i = Arrays.binarySearch(arc, at);
        if (i < 0) i = -i - 2;
        i = Math.max(0, Math.min(n - 2, i));
        double span = arc[i + 1] - arc[i];
        double t = span > 0 ? (at - arc[i]) / span : 0;
        double tx = pos[3 * i + 3] - pos[3 * i], ty = pos[3 * i + 4] - pos[3 * i + 1], tz = pos[3 * i + 5] - pos[3 * i + 2];
        double tl = Math.sqrt(tx * tx + ty * ty + tz * tz);
        double nx = normal[3 * i] + t * (normal[3 * i + 3] - normal[3 * i]);
        double ny = normal[3 * i + 1] + t * (normal[3 * i + 4] - normal[3 * i + 1]);
        double nz = normal[3 * i + 2] + t * (normal[3 * i + 5] - normal[3 * i + 2]);
        if (tl > 0) {
            tx /= tl;
            ty /= tl;
            tz /= tl;
        }
        double dot = nx * tx + ny * ty + nz * tz;
        nx -= dot * tx;
        ny -= dot * ty;
        nz -= dot * tz;
        double nl = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (nl > 0) {
            nx /= nl;
            ny /= nl;
            nz /= nl;
        }
        for (int k = 0; k < 3; k++) dest[k] = lerp(pos, i, t, k);
        dest[3] = (float) tx;
        dest[4] = (float) ty;
        dest[5] = (float) tz;
        dest[6] = (float) nx;
        dest[7] = (float) ny;
        dest[8] = (float) nz;
        return dest;
    }
}
