package dev.kitsuke.cloth;

import static dev.kitsuke.cloth.Lanes.diff;
import static dev.kitsuke.cloth.Lanes.dot;
import static dev.kitsuke.cloth.Lanes.lin;
import static dev.kitsuke.cloth.Lanes.square;
import static dev.kitsuke.cloth.Lanes.subAdd;
import static dev.kitsuke.cloth.Lanes.sumTimes;

/**
 * The stretch phase of a {@link Relaxer} iteration (PAPER.md A3): 2D shape matching per triangle, each
 * rest triangle rotated onto the current one by the best rotation and its corners pulling toward it.
 * The triangles go in blocks: their edges are gathered into lanes, the fit runs lane-wise (loops the
 * JIT vectorizes, {@link Lanes}), then each triangle's pulls go into the accumulator in triangle order,
 * the few special ones (degenerate, or to be turned back over) taking the exact in-plane fit instead.
 * No allocation.
 */
final class ShapeMatcher {
    private static final float THIRD = 1f / 3;
    /** Triangles per block: the lanes of a block stay in the cache. */
    static final int BLOCK = 512;

    private ShapeMatcher() {
    }

    /**
     * Lanes of one block of triangles (BLOCK floats each, named as in {@link #fit}), the rest shapes of a
     * model's triangles as lanes block by block, and scratch.
     */
    static final class Scratch {
        final float[] e1x = lane(), e1y = lane(), e1z = lane(), e2x = lane(), e2y = lane(), e2z = lane();
        final float[] a0x = lane(), a0y = lane(), a0z = lane(), a1x = lane(), a1y = lane(), a1z = lane();
        final float[] nx = lane(), ny = lane(), nz = lane(), s00 = lane(), s11 = lane(), s01 = lane();
        final float[] d2 = lane(), tr = lane(), margin = lane(), delta = lane(), k = lane(), kn = lane();
        final float[] m00 = lane(), m01 = lane(), m11 = lane(), gx = lane(), gy = lane(), gz = lane();
        final float[] c0x = lane(), c0y = lane(), c0z = lane(), c1x = lane(), c1y = lane(), c1z = lane();
        final float[] ux = lane(), uy = lane(), uz = lane(), vx = lane(), vy = lane(), vz = lane();
        final float[] bx = lane(), by = lane(), bz = lane(), facing = lane();
        /** The vector lanes by component (x, y, z), for the loops over components in {@link #fit}. */
        final float[][] e1 = {e1x, e1y, e1z}, e2 = {e2x, e2y, e2z}, a0 = {a0x, a0y, a0z}, a1 = {a1x, a1y, a1z};
        final float[][] nrm = {nx, ny, nz}, c0 = {c0x, c0y, c0z}, c1 = {c1x, c1y, c1z}, g = {gx, gy, gz};
        final float[][] u = {ux, uy, uz}, v = {vx, vy, vz};
        /** #blocks*5 lanes: rest corners 1 and 2 relative to the rest centroid (r1x, r1y, r2x, r2y), rest area w. */
        private final float[][] rest;
        /** The current block's rest lanes. */
        float[] r1x, r1y, r2x, r2y, w;
        /** 3 doubles for a degenerate triangle's frame. */
        final double[] frame = new double[3];

        /** @param m the model whose rest shapes the lanes hold */
        Scratch(ClothModel m) {
            int nf = m.triangleCount(), blocks = (nf + BLOCK - 1) / BLOCK;
            rest = new float[5 * blocks][BLOCK];
            for (int f = 0; f < nf; f++) {
                for (int c = 0; c < 5; c++) rest[5 * (f / BLOCK) + c][f % BLOCK] = m.restShape[5 * f + c];
            }
        }

        /** @param other scratch whose rest lanes this one shares (lanes of its own, for another thread) */
        Scratch(Scratch other) {
            rest = other.rest;
        }

        /** Makes block b's rest lanes current. */
        void select(int b) {
            r1x = rest[5 * b];
            r1y = rest[5 * b + 1];
            r2x = rest[5 * b + 2];
            r2y = rest[5 * b + 3];
            w = rest[5 * b + 4];
        }

        private static float[] lane() {
            return new float[BLOCK];
        }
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
     * @param s       scratch lanes
     */
    static void match(ClothModel m, boolean[] active, float[] p, float[] closest, float[] normal, float unflipDistance, float[] acc, float[] triN, Scratch s) {
        match(m, active, p, closest, normal, unflipDistance, 0, blocks(m), acc, null, null, triN, s);
    }

    /** @return the blocks of {@link #BLOCK} triangles of the model (the last one may be short) */
    static int blocks(ClothModel m) {
        return (m.triangleCount() + BLOCK - 1) / BLOCK;
    }

    /**
     * {@link #match} of the triangles in blocks b0..b1-1, for one part of a split phase: the pull of a
     * corner whose vertex is shared with another part's triangles is written into slots instead of being
     * added into acc (corner c = 3f + k at slots[3c]), to be added up in triangle order later
     * ({@link VertexMover#gather}); a triangle not taking part writes no slots.
     *
     * @param slots  #F*9, or null when no vertex is shared (all into acc)
     * @param shared #V the vertices whose pulls go into slots, or null for none
     */
    static void match(ClothModel m, boolean[] active, float[] p, float[] closest, float[] normal, float unflipDistance, int b0, int b1,
                      float[] acc, float[] slots, boolean[] shared, float[] triN, Scratch s) {
        int nf = m.tri.length / 3;
        for (int b = b0; b < b1; b++) {
            int f0 = b * BLOCK, n = Math.min(BLOCK, nf - f0);
            s.select(b);
            gather(m, p, closest != null ? normal : null, f0, n, s);
            fit(n, s);
            if (closest != null) dot(s.nx, s.ny, s.nz, s.bx, s.by, s.bz, n, s.facing);
            pull(m, active, p, closest, normal, unflipDistance, f0, n, acc, slots, shared, triN, s);
        }
    }

    /** The edges e1 = p1 - p0, e2 = p2 - p0 of triangles f0..f0+n-1 into the lanes. */
    private static void gather(ClothModel m, float[] p, float[] normal, int f0, int n, Scratch s) {
        int[] t = m.tri;
        for (int j = 0; j < n; j++) {
            int f = f0 + j, i0 = 3 * t[3 * f], i1 = 3 * t[3 * f + 1], i2 = 3 * t[3 * f + 2];
            if (normal != null) {
                s.bx[j] = normal[i0] + normal[i1] + normal[i2];
                s.by[j] = normal[i0 + 1] + normal[i1 + 1] + normal[i2 + 1];
                s.bz[j] = normal[i0 + 2] + normal[i1 + 2] + normal[i2 + 2];
            }
            float ox = p[i0], oy = p[i0 + 1], oz = p[i0 + 2];
            s.e1x[j] = p[i1] - ox;
            s.e1y[j] = p[i1 + 1] - oy;
            s.e1z[j] = p[i1 + 2] - oz;
            s.e2x[j] = p[i2] - ox;
            s.e2y[j] = p[i2 + 1] - oy;
            s.e2z[j] = p[i2 + 2] - oz;
        }
    }

    /**
     * The fit of the lanes' n triangles, lane-wise: the front normals and the pulls u, v of corners 1 and 2.
     * A vector's components go through one call in a loop over them: each call is a loop the JIT
     * compiles (and vectorizes) into fit, so fewer of them make fit quicker to compile.
     */
    private static void fit(int n, Scratch s) {
        float[][] e1 = s.e1, e2 = s.e2, a0 = s.a0, a1 = s.a1, c0 = s.c0, c1 = s.c1, g = s.g, u = s.u, v = s.v;
        float[] w = s.w;
        // covariance columns A0 = e1 r1x + e2 r2x, A1 = e1 r1y + e2 r2y (float keeps them normal down to 0.01 mm triangles)
        for (int c = 0; c < 3; c++) lin(e1[c], s.r1x, e2[c], s.r2x, n, a0[c]);
        for (int c = 0; c < 3; c++) lin(e1[c], s.r1y, e2[c], s.r2y, n, a1[c]);
        // A0 x A1 points along the current front normal; its length is sqrt(det A^T A)
        for (int c = 0; c < 3; c++) diff(a0[(c + 1) % 3], a1[(c + 2) % 3], a0[(c + 2) % 3], a1[(c + 1) % 3], n, s.nrm[c]);
        // S = A^T A, d2 = det S
        square(s.a0x, s.a0y, s.a0z, n, s.s00);
        square(s.a1x, s.a1y, s.a1z, n, s.s11);
        dot(s.a0x, s.a0y, s.a0z, s.a1x, s.a1y, s.a1z, n, s.s01);
        square(s.nx, s.ny, s.nz, n, s.d2);
        // tr S, and the margin d2 - 1e-8 tr^2 (not positive: degenerate)
        traceAndMargin(n, s);
        // R = A (sqrt S)^-1 with sqrt S = (S + delta I) / tau, delta = sqrt det S, tau = sqrt(tr S + 2 delta); k = 1 / (delta tau)
        roots(n, s);
        // w (sqrt S)^-1 = (S + delta I) k w with S's diagonal swapped and off-diagonal negated
        sumTimes(s.s11, s.delta, s.k, w, n, s.m00);
        offDiagonal(n, s);
        sumTimes(s.s00, s.delta, s.k, w, n, s.m11);
        // w R = A w (sqrt S)^-1, columns c0, c1
        for (int c = 0; c < 3; c++) lin(a0[c], s.m00, a1[c], s.m01, n, c0[c]);
        for (int c = 0; c < 3; c++) lin(a0[c], s.m01, a1[c], s.m11, n, c1[c]);
        // pulls w (R r_k - q_k) of corners 1 and 2, with q_k = e_k - g / w, g = (e_1 + e_2) w / 3
        for (int c = 0; c < 3; c++) sumTimes(e1[c], e2[c], w, THIRD, n, g[c]);
        for (int c = 0; c < 3; c++) lin(c0[c], s.r1x, c1[c], s.r1y, n, u[c]);
        for (int c = 0; c < 3; c++) lin(c0[c], s.r2x, c1[c], s.r2y, n, v[c]);
        for (int c = 0; c < 3; c++) subAdd(w, e1[c], g[c], n, u[c]);
        for (int c = 0; c < 3; c++) subAdd(w, e2[c], g[c], n, v[c]);
    }

    // the loops of fit that are not a Lanes shape, as methods of their own: fit's own loops run 3 times a
    // call, so the JIT compiles fit once instead of also at a loop entry (on-stack replacement) while warming up

    private static void traceAndMargin(int n, Scratch s) {
        float[] s00 = s.s00, s11 = s.s11, d2 = s.d2, tr = s.tr, margin = s.margin;
        for (int j = 0; j < n; j++) {
            tr[j] = s00[j] + s11[j];
            margin[j] = d2[j] - 1e-8f * tr[j] * tr[j];
        }
    }

    private static void roots(int n, Scratch s) {
        float[] d2 = s.d2, tr = s.tr, delta = s.delta, k = s.k, kn = s.kn;
        for (int j = 0; j < n; j++) {
            float dl = (float) Math.sqrt(d2[j]);
            float tau = (float) Math.sqrt(tr[j] + 2 * dl);
            float kk = 1 / (dl * tau);
            delta[j] = dl;
            k[j] = kk;
            kn[j] = kk * tau;
        }
    }

    private static void offDiagonal(int n, Scratch s) {
        float[] m01 = s.m01, s01 = s.s01, k = s.k, w = s.w;
        for (int j = 0; j < n; j++) m01[j] = -s01[j] * (k[j] * w[j]);
    }

    /**
     * Each triangle's pulls into acc, in triangle order (or into its slots), and its unit front normal into
     * triN; a special triangle (degenerate, or near the body with its front toward it) takes {@link #matchInPlane}.
     */
    private static void pull(ClothModel m, boolean[] active, float[] p, float[] closest, float[] normal, float unflipDistance,
                             int f0, int n, float[] acc, float[] slots, boolean[] shared, float[] triN, Scratch s) {
        int[] t = m.tri;
        for (int j = 0; j < n; j++) {
            int f = f0 + j;
            if (active != null && !active[f]) continue;
            int i0 = 3 * t[3 * f], i1 = 3 * t[3 * f + 1], i2 = 3 * t[3 * f + 2];
            float nx = s.nx[j], ny = s.ny[j], nz = s.nz[j];
            boolean special = !(s.margin[j] > 0);
            if (!special && closest != null) {
                special = s.facing[j] < 0 && near(p, closest, normal, i0, unflipDistance)
                        && near(p, closest, normal, i1, unflipDistance) && near(p, closest, normal, i2, unflipDistance);
            }
            if (special) {
                frontNormal(s.e1x[j], s.e1y[j], s.e1z[j], s.e2x[j], s.e2y[j], s.e2z[j], triN, 3 * f);
                matchInPlane(p, closest, normal, unflipDistance, i0, i1, i2, m.restLocal, 6 * f, s.w[j], acc, slots, shared, 9 * f, s.frame);
                continue;
            }
            float kn = s.kn[j];
            triN[3 * f] = nx * kn;
            triN[3 * f + 1] = ny * kn;
            triN[3 * f + 2] = nz * kn;
            float ux = s.ux[j], uy = s.uy[j], uz = s.uz[j], vx = s.vx[j], vy = s.vy[j], vz = s.vz[j];
            if (shared != null && (shared[i0 / 3] || shared[i1 / 3] || shared[i2 / 3])) {
                // corner 0 takes minus the others (adding the negation is subtracting, bit for bit)
                add(acc, slots, shared, i0, 9 * f, -(ux + vx), -(uy + vy), -(uz + vz));
                add(acc, slots, shared, i1, 9 * f + 3, ux, uy, uz);
                add(acc, slots, shared, i2, 9 * f + 6, vx, vy, vz);
                continue;
            }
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
     * in that plane (the angle of the 2x2 covariance's trace and antisymmetric part). The pulls go into acc,
     * or a shared vertex's into the slots from slot0 ({@link #match}).
     */
    private static void matchInPlane(float[] p, float[] closest, float[] normal, float unflipDistance, int i0, int i1, int i2,
                                     float[] r, int o, double w, float[] acc, float[] slots, boolean[] shared, int slot0, double[] frame) {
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
        pull(acc, slots, shared, i0, slot0, w, cx, cy, cz, co * r0x - si * r0y, si * r0x + co * r0y, ax, ay, az, bx, by, bz, x0, y0, z0);
        pull(acc, slots, shared, i1, slot0 + 3, w, cx, cy, cz, co * r1x - si * r1y, si * r1x + co * r1y, ax, ay, az, bx, by, bz, x1, y1, z1);
        pull(acc, slots, shared, i2, slot0 + 6, w, cx, cy, cz, co * r2x - si * r2y, si * r2x + co * r2y, ax, ay, az, bx, by, bz, x2, y2, z2);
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

    private static void pull(float[] acc, float[] slots, boolean[] shared, int i, int slot, double w, double cx, double cy, double cz,
                             double gu, double gv, double ax, double ay, double az, double bx, double by, double bz, double x, double y, double z) {
        add(acc, slots, shared, i, slot, (float) (w * (cx + gu * ax + gv * bx - x)), (float) (w * (cy + gu * ay + gv * by - y)),
                (float) (w * (cz + gu * az + gv * bz - z)));
    }

    /** The pull (x, y, z) of the vertex at i: into acc, or for a shared vertex into the slots at slot. */
    private static void add(float[] acc, float[] slots, boolean[] shared, int i, int slot, float x, float y, float z) {
        if (shared != null && shared[i / 3]) {
            slots[slot] = x;
            slots[slot + 1] = y;
            slots[slot + 2] = z;
        } else {
            acc[i] += x;
            acc[i + 1] += y;
            acc[i + 2] += z;
        }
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
