package dev.kitsuke.cloth;

/**
 * The stretch phase of a {@link Relaxer} iteration (PAPER.md A3): 2D shape matching per triangle, each
 * rest triangle rotated onto the current one by the best rotation and its corners pulling toward it.
 * Loops over packed arrays; no allocation.
 */
final class ShapeMatcher {
    private static final float THIRD = 1f / 3;

    private ShapeMatcher() {
    }

    /**
     * 2D shape matching per triangle: the rest triangle is rotated onto the current one by the best
     * rotation (the polar factor R = A (A^T A)^-1/2 of the 3x2 covariance A of current against rest
     * corners, in closed form) and placed at the current centroid; each corner's pull toward it, weighted
     * by rest area, goes into acc. A triangle near the body whose front faces the body is matched in the
     * body's tangent plane with its front toward the body normal instead, which turns it back over
     * ({@link #matchInPlane}); so is a degenerate (collinear) one.
     * <p>
     * With the rest corners r_k relative to their centroid (so r_0 = -r_1 - r_2) the covariance is
     * A = e_1 r_1^T + e_2 r_2^T over the current edges e_k = p_k - p_0, and the pulls R r_k - q_k of the
     * corners (q_k relative to the current centroid) sum to zero, so corner 0 takes minus the other two:
     * one stream of 5 rest floats per triangle and no centroid arithmetic.
     *
     * @param closest #V*3 tracked body points, or null without a body
     * @param normal  #V*3 tracked body normals (read only when closest is not null)
     * @param active  #F triangles taking part, or null for all
     * @param acc     #V*3 accumulator, added to
     * @param triN    #F*3 receives each triangle's unit front normal (0 when degenerate)
     * @param frame   3 doubles of scratch
     */
    static void match(ClothModel m, boolean[] active, float[] p, float[] closest, float[] normal, float unflipDistance, float[] acc, float[] triN, double[] frame) {
        int[] t = m.tri;
        float[] r = m.restShape;
        int nf = t.length / 3;
        for (int f = 0; f < nf; f++) {
            if (active != null && !active[f]) continue;
            int i0 = 3 * t[3 * f], i1 = 3 * t[3 * f + 1], i2 = 3 * t[3 * f + 2];
            float ox = p[i0], oy = p[i0 + 1], oz = p[i0 + 2];
            float e1x = p[i1] - ox, e1y = p[i1 + 1] - oy, e1z = p[i1 + 2] - oz;
            float e2x = p[i2] - ox, e2y = p[i2 + 1] - oy, e2z = p[i2 + 2] - oz;
            int o = 5 * f;
            float r1x = r[o], r1y = r[o + 1], r2x = r[o + 2], r2y = r[o + 3], w = r[o + 4];
            // covariance columns A0 = sum q r_x, A1 = sum q r_y (float keeps them normal down to 0.01 mm triangles)
            float a0x = e1x * r1x + e2x * r2x, a0y = e1y * r1x + e2y * r2x, a0z = e1z * r1x + e2z * r2x;
            float a1x = e1x * r1y + e2x * r2y, a1y = e1y * r1y + e2y * r2y, a1z = e1z * r1y + e2z * r2y;
            // A0 x A1 points along the current front normal; its length is sqrt(det A^T A)
            float nx = a0y * a1z - a0z * a1y, ny = a0z * a1x - a0x * a1z, nz = a0x * a1y - a0y * a1x;
            float s00 = a0x * a0x + a0y * a0y + a0z * a0z, s11 = a1x * a1x + a1y * a1y + a1z * a1z;
            float s01 = a0x * a1x + a0y * a1y + a0z * a1z;
            float d2 = nx * nx + ny * ny + nz * nz, tr = s00 + s11;
            boolean special = !(d2 > 1e-8f * tr * tr);
            if (!special && closest != null) {
                float bx = normal[i0] + normal[i1] + normal[i2], by = normal[i0 + 1] + normal[i1 + 1] + normal[i2 + 1], bz = normal[i0 + 2] + normal[i1 + 2] + normal[i2 + 2];
                special = nx * bx + ny * by + nz * bz < 0 && near(p, closest, normal, i0, unflipDistance)
                        && near(p, closest, normal, i1, unflipDistance) && near(p, closest, normal, i2, unflipDistance);
            }
            if (special) {
                frontNormal(e1x, e1y, e1z, e2x, e2y, e2z, triN, 3 * f);
                matchInPlane(p, closest, normal, unflipDistance, i0, i1, i2, m.restLocal, 6 * f, w, acc, frame);
                continue;
            }
            // R = A (sqrt S)^-1 with sqrt S = (S + delta I) / tau, delta = sqrt det S, tau = sqrt(tr S + 2 delta)
            float delta = (float) Math.sqrt(d2);
            float tau = (float) Math.sqrt(tr + 2 * delta);
            float k = 1 / (delta * tau);
            float kn = k * tau;
            triN[3 * f] = nx * kn;
            triN[3 * f + 1] = ny * kn;
            triN[3 * f + 2] = nz * kn;
            // w R as w A (sqrt S)^-1, columns c0, c1
            float kw = k * w;
            float m00 = (s11 + delta) * kw, m01 = -s01 * kw, m11 = (s00 + delta) * kw;
            float c0x = a0x * m00 + a1x * m01, c0y = a0y * m00 + a1y * m01, c0z = a0z * m00 + a1z * m01;
            float c1x = a0x * m01 + a1x * m11, c1y = a0y * m01 + a1y * m11, c1z = a0z * m01 + a1z * m11;
            // pulls w (R r_k - q_k) of corners 1 and 2, with q_k = e_k - (e_1 + e_2) / 3
            float w3 = w * THIRD;
            float gx = (e1x + e2x) * w3, gy = (e1y + e2y) * w3, gz = (e1z + e2z) * w3;
            float ux = c0x * r1x + c1x * r1y - w * e1x + gx, uy = c0y * r1x + c1y * r1y - w * e1y + gy, uz = c0z * r1x + c1z * r1y - w * e1z + gz;
            float vx = c0x * r2x + c1x * r2y - w * e2x + gx, vy = c0y * r2x + c1y * r2y - w * e2y + gy, vz = c0z * r2x + c1z * r2y - w * e2z + gz;
            acc[i0] -= ux + vx;
            acc[i0 + 1] -= uy + vy;
            acc[i0 + 2] -= uz + vz;
            acc[i1] += ux;
            acc[i1 + 1] += uy;
            acc[i1 + 2] += uz;
            acc[i2] += vx;
            acc[i2 + 1] += vy;
            acc[i2 + 2] += vz;
        }
    }

    /**
     * Shape matching of one triangle in a chosen plane: the body's tangent plane, front toward the body
     * normal, when the triangle faces the body (un-flipping); else the plane of the triangle (or, when it
     * is degenerate, any plane through its longest edge). The rest triangle gets the best rotation
     * in that plane (the angle of the 2x2 covariance's trace and antisymmetric part).
     */
    private static void matchInPlane(float[] p, float[] closest, float[] normal, float unflipDistance, int i0, int i1, int i2,
                                     float[] r, int o, double w, float[] acc, double[] frame) {
        double x0 = p[i0], y0 = p[i0 + 1], z0 = p[i0 + 2];
        double x1 = p[i1], y1 = p[i1 + 1], z1 = p[i1 + 2];
        double x2 = p[i2], y2 = p[i2 + 1], z2 = p[i2 + 2];
        double cx = (x0 + x1 + x2) / 3, cy = (y0 + y1 + y2) / 3, cz = (z0 + z1 + z2) / 3;
        double e1x = x1 - x0, e1y = y1 - y0, e1z = z1 - z0;
        double e2x = x2 - x0, e2y = y2 - y0, e2z = z2 - z0;
        double mx = e1y * e2z - e1z * e2y, my = e1z * e2x - e1x * e2z, mz = e1x * e2y - e1y * e2x;
        if (closest != null && near(p, closest, normal, i0, unflipDistance) && near(p, closest, normal, i1, unflipDistance)
                && near(p, closest, normal, i2, unflipDistance)) {
            double bx = normal[i0] + normal[i1] + normal[i2], by = normal[i0 + 1] + normal[i1 + 1] + normal[i2 + 1], bz = normal[i0 + 2] + normal[i1 + 2] + normal[i2 + 2];
            if ((mx * bx + my * by + mz * bz <= 0) && bx * bx + by * by + bz * bz > 0) {
                mx = bx;
                my = by;
                mz = bz;
            }
        }
        double ml2 = mx * mx + my * my + mz * mz;
        if (!(ml2 > 0)) {
            // collinear or coincident corners: any plane through the longest edge will do
            perpendicular(e1x, e1y, e1z, e2x, e2y, e2z, frame);
            mx = frame[0];
            my = frame[1];
            mz = frame[2];
            ml2 = 1;
        }
        double inv = 1 / Math.sqrt(ml2);
        mx *= inv;
        my *= inv;
        mz *= inv;
        // in-plane axis a: the first edge without its normal part (or the second, or any)
        double d = e1x * mx + e1y * my + e1z * mz;
        double ax = e1x - d * mx, ay = e1y - d * my, az = e1z - d * mz;
        double al2 = ax * ax + ay * ay + az * az;
        if (!(al2 > 1e-30)) {
            d = e2x * mx + e2y * my + e2z * mz;
            ax = e2x - d * mx;
            ay = e2y - d * my;
            az = e2z - d * mz;
            al2 = ax * ax + ay * ay + az * az;
        }
        if (!(al2 > 1e-30)) {
            perpendicular(mx, my, mz, mx, my, mz, frame);
            ax = frame[0];
            ay = frame[1];
            az = frame[2];
            al2 = 1;
        }
        inv = 1 / Math.sqrt(al2);
        ax *= inv;
        ay *= inv;
        az *= inv;
        double bx = my * az - mz * ay, by = mz * ax - mx * az, bz = mx * ay - my * ax;
        // current corners in the (a, b) frame, relative to the centroid
        double q0x = (x0 - cx) * ax + (y0 - cy) * ay + (z0 - cz) * az, q0y = (x0 - cx) * bx + (y0 - cy) * by + (z0 - cz) * bz;
        double q1x = (x1 - cx) * ax + (y1 - cy) * ay + (z1 - cz) * az, q1y = (x1 - cx) * bx + (y1 - cy) * by + (z1 - cz) * bz;
        double q2x = (x2 - cx) * ax + (y2 - cy) * ay + (z2 - cz) * az, q2y = (x2 - cx) * bx + (y2 - cy) * by + (z2 - cz) * bz;
        double r0x = r[o], r0y = r[o + 1], r1x = r[o + 2], r1y = r[o + 3], r2x = r[o + 4], r2y = r[o + 5];
        double sxx = q0x * r0x + q1x * r1x + q2x * r2x, sxy = q0x * r0y + q1x * r1y + q2x * r2y;
        double syx = q0y * r0x + q1y * r1x + q2y * r2x, syy = q0y * r0y + q1y * r1y + q2y * r2y;
        double co = sxx + syy, si = syx - sxy;
        double h = Math.sqrt(co * co + si * si);
        if (h > 0) {
            co /= h;
            si /= h;
        } else {
            co = 1;
            si = 0;
        }
        pull(acc, i0, w, cx, cy, cz, co * r0x - si * r0y, si * r0x + co * r0y, ax, ay, az, bx, by, bz, x0, y0, z0);
        pull(acc, i1, w, cx, cy, cz, co * r1x - si * r1y, si * r1x + co * r1y, ax, ay, az, bx, by, bz, x1, y1, z1);
        pull(acc, i2, w, cx, cy, cz, co * r2x - si * r2y, si * r2x + co * r2y, ax, ay, az, bx, by, bz, x2, y2, z2);
    }

    private static void frontNormal(float e1x, float e1y, float e1z, float e2x, float e2y, float e2z, float[] dest, int i) {
        double x = (double) e1y * e2z - (double) e1z * e2y, y = (double) e1z * e2x - (double) e1x * e2z, z = (double) e1x * e2y - (double) e1y * e2x;
        double l = Math.sqrt(x * x + y * y + z * z);
        double k = l > 0 ? 1 / l : 0;
        dest[i] = (float) (x * k);
        dest[i + 1] = (float) (y * k);
        dest[i + 2] = (float) (z * k);
    }

    private static boolean near(float[] p, float[] closest, float[] normal, int i, float dist) {
        return (p[i] - closest[i]) * normal[i] + (p[i + 1] - closest[i + 1]) * normal[i + 1] + (p[i + 2] - closest[i + 2]) * normal[i + 2] < dist;
    }

    private static void pull(float[] acc, int i, double w, double cx, double cy, double cz, double gu, double gv,
                             double ax, double ay, double az, double bx, double by, double bz, double x, double y, double z) {
        acc[i] += (float) (w * (cx + gu * ax + gv * bx - x));
        acc[i + 1] += (float) (w * (cy + gu * ay + gv * by - y));
        acc[i + 2] += (float) (w * (cz + gu * az + gv * bz - z));
    }

    /** A unit vector perpendicular to the longer of (ux,uy,uz) and (vx,vy,vz) (any unit vector when both are 0). */
    private static void perpendicular(double ux, double uy, double uz, double vx, double vy, double vz, double[] dest) {
        if (vx * vx + vy * vy + vz * vz > ux * ux + uy * uy + uz * uz) {
            ux = vx;
            uy = vy;
            uz = vz;
        }
        // cross with the axis the vector is least aligned with
        double ex = 0, ey = 0, ez = 0;
        double fx = Math.abs(ux), fy = Math.abs(uy), fz = Math.abs(uz);
        if (fx <= fy && fx <= fz) ex = 1;
        else if (fy <= fz) ey = 1;
        else ez = 1;
        double px = uy * ez - uz * ey, py = uz * ex - ux * ez, pz = ux * ey - uy * ex;
        double l = Math.sqrt(px * px + py * py + pz * pz);
        if (l > 0) {
            dest[0] = px / l;
            dest[1] = py / l;
            dest[2] = pz / l;
        } else {
            dest[0] = 0;
            dest[1] = 0;
            dest[2] = 1;
        }
    }
}
