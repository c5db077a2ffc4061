package dev.kitsuke.cloth;

/**
 * The phases of a {@link Relaxer} iteration as static kernels over packed arrays (PAPER.md A3): each
 * loads into locals, skips degenerate cases, writes back. No allocation.
 */
final class RelaxKernels {
    private static final float THIRD = 1f / 3;
    /** Folds up to 45° use the plane projection; sharper ones the exact turn (the projection would shorten the wings). */
    private static final float GENTLE_FOLD_COS = 0.7071f;

    private RelaxKernels() {
    }

    /**
     * Moves each free vertex {@code step} toward -Y; a vertex touching the body keeps only (1 - friction)
     * of the step's part along the body (tangential), all of its part into the body (which the collision
     * step then takes back).
     *
     * @param contact #V touching flags, or null without a body
     * @param normal  #V*3 body normals at the tracked points (read where contact is true)
     */
    static void gravity(float[] p, boolean[] pinned, boolean[] contact, float[] normal, int n, float step, float friction) {
        for (int v = 0; v < n; v++) {
            if (pinned[v]) continue;
            int i = 3 * v;
            if (contact != null && contact[v]) {
                // g = -step*Y; keep g_n + (1 - friction) g_t, i.e. add friction*step*(Y - ny*n)
                float ny = normal[i + 1], k = friction * step;
                p[i] -= k * ny * normal[i];
                p[i + 1] += -step + k * (1 - ny * ny);
                p[i + 2] -= k * ny * normal[i + 2];
            } else {
                p[i + 1] -= step;
            }
        }
    }

    /**
     * 2D shape matching per triangle: the rest triangle is rotated onto the current one by the best
     * rotation (the polar factor R = A (A^T A)^-1/2 of the 3x2 covariance A of current against rest
     * corners, in closed form) and placed at the current centroid; each corner's pull toward it, weighted
     * by rest area, goes into acc. A triangle near the body whose front faces the body is matched in the
     * body's tangent plane with its front toward the body normal instead, which turns it back over
     * ({@link #matchInPlane}); so is a degenerate (collinear) one.
     *
     * @param closest #V*3 tracked body points, or null without a body
     * @param normal  #V*3 tracked body normals (read only when closest is not null)
     * @param active  #F triangles taking part, or null for all
     * @param acc     #V*3 accumulator, added to
     * @param triN    #F*3 receives each triangle's unit front normal (0 when degenerate)
     * @param frame   3 doubles of scratch
     */
    static void shapeMatch(ClothModel m, boolean[] active, float[] p, float[] closest, float[] normal, float unflipDistance, float[] acc, float[] triN, double[] frame) {
        int[] t = m.tri;
        float[] r = m.restLocal;
        float[] area = m.restArea;
        int nf = t.length / 3;
        for (int f = 0; f < nf; f++) {
            if (active != null && !active[f]) continue;
            int i0 = 3 * t[3 * f], i1 = 3 * t[3 * f + 1], i2 = 3 * t[3 * f + 2];
            // corners relative to the centroid, from the edges (differences of nearby floats are exact)
            float e1x = p[i1] - p[i0], e1y = p[i1 + 1] - p[i0 + 1], e1z = p[i1 + 2] - p[i0 + 2];
            float e2x = p[i2] - p[i0], e2y = p[i2 + 1] - p[i0 + 1], e2z = p[i2 + 2] - p[i0 + 2];
            float x0 = -(e1x + e2x) * THIRD, y0 = -(e1y + e2y) * THIRD, z0 = -(e1z + e2z) * THIRD;
            float x1 = e1x + x0, y1 = e1y + y0, z1 = e1z + z0;
            float x2 = e2x + x0, y2 = e2y + y0, z2 = e2z + z0;
            int o = 6 * f;
            float r0x = r[o], r0y = r[o + 1], r1x = r[o + 2], r1y = r[o + 3], r2x = r[o + 4], r2y = r[o + 5];
            float w = area[f];
            // covariance columns A0 = sum q r_x, A1 = sum q r_y (float keeps them normal down to 0.01 mm triangles)
            float a0x = x0 * r0x + x1 * r1x + x2 * r2x, a0y = y0 * r0x + y1 * r1x + y2 * r2x, a0z = z0 * r0x + z1 * r1x + z2 * r2x;
            float a1x = x0 * r0y + x1 * r1y + x2 * r2y, a1y = y0 * r0y + y1 * r1y + y2 * r2y, a1z = z0 * r0y + z1 * r1y + z2 * r2y;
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
                matchInPlane(p, closest, normal, unflipDistance, i0, i1, i2, r, o, w, acc, frame);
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
            float m00 = (s11 + delta) * k, m01 = -s01 * k, m11 = (s00 + delta) * k;
            float c0x = a0x * m00 + a1x * m01, c0y = a0y * m00 + a1y * m01, c0z = a0z * m00 + a1z * m01;
            float c1x = a0x * m01 + a1x * m11, c1y = a0y * m01 + a1y * m11, c1z = a0z * m01 + a1z * m11;
            // goal g = c + R r; the pull is g - p = R r - q
            acc[i0] += w * (c0x * r0x + c1x * r0y - x0);
            acc[i0 + 1] += w * (c0y * r0x + c1y * r0y - y0);
            acc[i0 + 2] += w * (c0z * r0x + c1z * r0y - z0);
            acc[i1] += w * (c0x * r1x + c1x * r1y - x1);
            acc[i1 + 1] += w * (c0y * r1x + c1y * r1y - y1);
            acc[i1 + 2] += w * (c0z * r1x + c1z * r1y - z1);
            acc[i2] += w * (c0x * r2x + c1x * r2y - x2);
            acc[i2 + 1] += w * (c0y * r2x + c1y * r2y - y2);
            acc[i2 + 2] += w * (c0z * r2x + c1z * r2y - z2);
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

    /**
     * Hinge flattening per interior edge a-b with wings c and d: each wing moves half way toward the plane
     * of the other wing's triangle (for a gentle fold, up to 45°, that is a turn about the hinge toward a
     * 180° dihedral angle, to first order, and needs no square root); a sharper fold takes the exact turn
     * ({@link #unfold}): the projection would shorten its wings, and past 90° fold them further. The hinge vertices
     * take the opposite of the mean, so the correction neither translates the cloth nor inflates a
     * closed tube, and a sharp crease spreads out into a smooth bend.
     *
     * @param pairs #B*4 (a, b, c, d)
     * @param tris   #B*2 (triangle with c, triangle with d)
     * @param active #V vertices taking part (a hinge with any other is skipped), or null for all
     * @param triN   #F*3 unit triangle normals
     * @param acc   #V*3 accumulator, added to
     * @param g     6 floats of scratch
     */
    static void bend(int[] pairs, int[] tris, boolean[] active, float[] triN, float[] p, float[] acc, float[] g) {
        int nb = pairs.length / 4;
        for (int e = 0; e < nb; e++) {
            if (active != null && !(active[pairs[4 * e]] && active[pairs[4 * e + 1]] && active[pairs[4 * e + 2]] && active[pairs[4 * e + 3]])) continue;
            int ia = 3 * pairs[4 * e], ib = 3 * pairs[4 * e + 1], ic = 3 * pairs[4 * e + 2], id = 3 * pairs[4 * e + 3];
            int f0 = 3 * tris[2 * e], f1 = 3 * tris[2 * e + 1];
            float n0x = triN[f0], n0y = triN[f0 + 1], n0z = triN[f0 + 2];
            float n1x = triN[f1], n1y = triN[f1 + 1], n1z = triN[f1 + 2];
            float ox = p[ia], oy = p[ia + 1], oz = p[ia + 2];
            float gcx, gcy, gcz, gdx, gdy, gdz;
            if (n0x * n1x + n0y * n1y + n0z * n1z >= GENTLE_FOLD_COS) {
                // c half way to the plane of (a, b, d), d half way to the plane of (a, b, c)
                float sc = -0.5f * ((p[ic] - ox) * n1x + (p[ic + 1] - oy) * n1y + (p[ic + 2] - oz) * n1z);
                float sd = -0.5f * ((p[id] - ox) * n0x + (p[id + 1] - oy) * n0y + (p[id + 2] - oz) * n0z);
                gcx = sc * n1x;
                gcy = sc * n1y;
                gcz = sc * n1z;
                gdx = sd * n0x;
                gdy = sd * n0y;
                gdz = sd * n0z;
            } else {
                if (!unfold(p, ia, ib, ic, id, g)) continue;
                gcx = g[0];
                gcy = g[1];
                gcz = g[2];
                gdx = g[3];
                gdy = g[4];
                gdz = g[5];
            }
            float mx = -0.5f * (gcx + gdx), my = -0.5f * (gcy + gdy), mz = -0.5f * (gcz + gdz);
            acc[ic] += gcx;
            acc[ic + 1] += gcy;
            acc[ic + 2] += gcz;
            acc[id] += gdx;
            acc[id + 1] += gdy;
            acc[id + 2] += gdz;
            acc[ia] += mx;
            acc[ia + 1] += my;
            acc[ia + 2] += mz;
            acc[ib] += mx;
            acc[ib + 1] += my;
            acc[ib + 2] += mz;
        }
    }

    /**
     * The exact half turn of both wings about the hinge toward 180°: c goes toward where the plane of a, b,
     * d continues past the hinge, at c's distance from it, and likewise d.
     *
     * @param g receives the corrections of c then d (6 floats)
     * @return false when the hinge or a wing is degenerate (no direction to turn)
     */
    static boolean unfold(float[] p, int ia, int ib, int ic, int id, float[] g) {
        float ox = p[ia], oy = p[ia + 1], oz = p[ia + 2];
        float hx = p[ib] - ox, hy = p[ib + 1] - oy, hz = p[ib + 2] - oz;
        float hl2 = hx * hx + hy * hy + hz * hz;
        if (!(hl2 > 0)) return false;
        float ih = 1 / hl2;
        float cx = p[ic] - ox, cy = p[ic + 1] - oy, cz = p[ic + 2] - oz;
        float dx = p[id] - ox, dy = p[id + 1] - oy, dz = p[id + 2] - oz;
        float cp = (cx * hx + cy * hy + cz * hz) * ih, dp = (dx * hx + dy * hy + dz * hz) * ih;
        // u, v: the wings' offsets from the hinge line
        float ux = cx - cp * hx, uy = cy - cp * hy, uz = cz - cp * hz;
        float vx = dx - dp * hx, vy = dy - dp * hy, vz = dz - dp * hz;
        float uu = ux * ux + uy * uy + uz * uz, vv = vx * vx + vy * vy + vz * vz;
        if (!(uu > 0 && vv > 0)) return false;
        // flat positions: c at |u| along -v, d at |v| along -u
        float k = 1 / (float) Math.sqrt(uu * vv);
        float sc = -uu * k, sd = -vv * k;
        g[0] = 0.5f * (sc * vx - ux);
        g[1] = 0.5f * (sc * vy - uy);
        g[2] = 0.5f * (sc * vz - uz);
        g[3] = 0.5f * (sd * ux - vx);
        g[4] = 0.5f * (sd * uy - vy);
        g[5] = 0.5f * (sd * uz - vz);
        return true;
    }

    /** p += ws * accS * scaleS + wb * accB * scaleB per free vertex; clears both accumulators. */
    static void apply(float[] p, float[] accS, float[] scaleS, float ws, float[] accB, float[] scaleB, float wb, boolean[] pinned, int n) {
        for (int v = 0; v < n; v++) {
            int i = 3 * v;
            if (!pinned[v]) {
                float ks = ws * scaleS[v], kb = wb * scaleB[v];
                p[i] += ks * accS[i] + kb * accB[i];
                p[i + 1] += ks * accS[i + 1] + kb * accB[i + 1];
                p[i + 2] += ks * accS[i + 2] + kb * accB[i + 2];
            }
            accS[i] = 0;
            accS[i + 1] = 0;
            accS[i + 2] = 0;
            accB[i] = 0;
            accB[i + 1] = 0;
            accB[i + 2] = 0;
        }
    }

    /**
     * Brings every edge whose length is off its rest length by more than the factor {@code limit} (above
     * 1 + limit or below 1 - limit times rest) back to that bound, moving both ends equally (only the free
     * one when the other is pinned), in edge order (Gauss-Seidel).
     *
     * @param active #V vertices taking part (an edge with any other is skipped), or null for all
     */
    static void limitStrain(int[] edges, float[] rest, float limit, boolean[] active, float[] p, boolean[] pinned) {
        int ne = rest.length;
        float hi = 1 + limit, lo = Math.max(0, 1 - limit);
        for (int e = 0; e < ne; e++) {
            int a = edges[2 * e], b = edges[2 * e + 1];
            if (active != null && !(active[a] && active[b])) continue;
            int ia = 3 * a, ib = 3 * b;
            float dx = p[ib] - p[ia], dy = p[ib + 1] - p[ia + 1], dz = p[ib + 2] - p[ia + 2];
            float l2 = dx * dx + dy * dy + dz * dz, max = hi * rest[e], min = lo * rest[e];
            // most edges pass here without a square root; a zero-length edge has no direction to grow in
            if (!(l2 > max * max) && !(l2 < min * min && l2 > 0)) continue;
            boolean pa = pinned[a], pb = pinned[b];
            if (pa && pb) continue;
            float l = (float) Math.sqrt(l2);
            float k = (l - (l2 > max * max ? max : min)) / l;
            float ka = pa ? 0 : pb ? k : 0.5f * k, kb = pb ? 0 : pa ? k : 0.5f * k;
            p[ia] += ka * dx;
            p[ia + 1] += ka * dy;
            p[ia + 2] += ka * dz;
            p[ib] -= kb * dx;
            p[ib + 1] -= kb * dy;
            p[ib + 2] -= kb * dz;
        }
    }

    /** Vertices closer than offset to their tracked point go to offset along its normal; far ones (not tracked this time) are left alone. */
    static void collide(float[] p, float[] closest, float[] normal, boolean[] pinned, boolean[] far, boolean[] contact, float offset, float slack, int n) {
        for (int v = 0; v < n; v++) {
            int i = 3 * v;
            if (far[v]) {
                contact[v] = false;
                continue;
            }
            float nx = normal[i], ny = normal[i + 1], nz = normal[i + 2];
            float s = (p[i] - closest[i]) * nx + (p[i + 1] - closest[i + 1]) * ny + (p[i + 2] - closest[i + 2]) * nz;
            if (s < offset && !pinned[v]) {
                p[i] = closest[i] + offset * nx;
                p[i + 1] = closest[i + 1] + offset * ny;
                p[i + 2] = closest[i + 2] + offset * nz;
                contact[v] = true;
            } else {
                contact[v] = s < offset + slack;
            }
        }
    }

    static void holdPins(float[] p, float[] prev, boolean[] pinned, int n) {
        for (int v = 0; v < n; v++) {
            if (pinned[v]) System.arraycopy(prev, 3 * v, p, 3 * v, 3);
        }
    }
}
