package dev.kitsuke.cloth;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.SurfaceTracker;

/**
 * The velocity-free cloth solver of PAPER.md A3: each iteration moves the vertices directly, phase by
 * phase, in a fixed order (gravity, shape matching with un-flipping, bending, friction, Skin-style
 * collision, bones, pins). The stretch and bending phases are Jacobi steps: every triangle (edge) adds
 * its correction into a per-vertex accumulator in index order, then each vertex moves by the weighted
 * mean, so the result does not depend on a sweep order and is bit-identical from run to run.
 * <p>
 * An instance holds the scratch arrays for one {@link ClothModel}; {@link #iterate} allocates nothing.
 * Not thread-safe: use one per thread.
 */
public final class Relaxer {
    private final ClothModel model;
    private final SurfaceTracker tracker;
    private final BoneSet bones;
    private final RelaxParams params;
    /** #V*3 positions at the start of the iteration. */
    private final float[] prev;
    /** #V*3 accumulated corrections. */
    private final float[] acc;
    /** 3 doubles of scratch for a degenerate triangle's frame. */
    private final double[] frame = new double[3];
    /** #F triangles taking part, or null for all. */
    private boolean[] activeTri;
    /** #V vertices taking part in bending, or null for all. */
    private boolean[] activeVertex;

    /**
     * @param model  the cloth
     * @param body   the body to keep the cloth outside of, or null for cloth in free space
     * @param bones  bone capsules to keep the cloth edges out of, or null for none
     * @param params the weights
     */
    public Relaxer(ClothModel model, Body body, BoneSet bones, RelaxParams params) {
        this.model = model;
        this.tracker = body == null ? null : new SurfaceTracker(body);
        this.bones = bones;
        this.params = params;
        prev = new float[model.vertexCount * 3];
        acc = new float[model.vertexCount * 3];
    }

    /** @return the weights */
    public RelaxParams params() {
        return params;
    }

    /**
     * Restricts the stretch and bending phases to part of the cloth, e.g. the part a wrap has placed
     * so far. Pin the vertices outside it (their positions mean nothing yet).
     *
     * @param activeTri    #F, the triangles taking part, or null for all (the arrays are kept, not copied)
     * @param activeVertex #V, the vertices whose hinges take part in bending, or null for all
     */
    public void setActive(boolean[] activeTri, boolean[] activeVertex) {
        this.activeTri = activeTri;
        this.activeVertex = activeVertex;
    }

    /**
     * Finds every vertex's nearest body point from scratch (BVH), e.g. after positions jumped.
     * Does nothing without a body.
     *
     * @param s the state to track
     */
    public void track(ClothState s) {
        if (tracker == null) return;
        tracker.init(s.pos, model.vertexCount, s.bodyTri, s.closest, s.normal);
        s.setTracked(true);
    }

    /**
     * Runs iterations.
     *
     * @param s          the state to relax (a state of this relaxer's model)
     * @param iterations how many
     */
    public void relax(ClothState s, int iterations) {
        for (int i = 0; i < iterations; i++) iterate(s);
    }

    /**
     * One iteration. Tracks the state first when it is not tracked yet.
     *
     * @param s the state to relax (a state of this relaxer's model)
     */
    public void iterate(ClothState s) {
        if (s.vertexCount() != model.vertexCount) throw new IllegalArgumentException("state has " + s.vertexCount() + " vertices, model " + model.vertexCount);
        int n = model.vertexCount;
        float[] p = s.pos;
        boolean onBody = tracker != null;
        if (onBody && !s.tracked()) track(s);
        // remember the start: friction damps this iteration's motion and pins return here
        System.arraycopy(p, 0, prev, 0, 3 * n);
        // gravity: every free vertex steps toward the ground
        gravity(p, s.pinned, n, params.gravityStep());
        // stretch: each triangle pulls toward its best-fit rest shape, turned front-out where flipped
        shapeMatch(model, activeTri, p, onBody ? s.closest : null, s.normal, params.unflipDistance(), acc, frame);
        apply(p, acc, model.invTriWeight, params.stiffness(), s.pinned, n);
        // bending: the two wings of each interior edge rotate toward a flat (180°) hinge
        bend(model.bendPairs, activeVertex, p, acc);
        apply(p, acc, model.invBendCount, params.bending(), s.pinned, n);
        if (onBody) {
            // friction: vertices touching the body keep only part of their tangential motion
            friction(p, prev, s.normal, s.contact, params.friction(), n);
            // Skin-style tracking: walk each vertex's nearest body point along the body
            tracker.update(p, n, s.bodyTri, s.closest, s.normal);
            // collision: a vertex closer than the offset goes back to the offset along the normal
            collide(p, s.closest, s.normal, s.pinned, s.contact, params.clothOffset(), params.contactSlack(), n);
        }
        if (bones != null) {
            // bones: points and edges out of the capsules where the surface test cannot see (thin parts)
            bones.pushPointsOut(p, n, params.boneMargin(), s.pinned);
            bones.pushEdgesOut(p, model.edges, model.edgeCount(), params.boneMargin(), s.pinned);
        }
        // pins: exactly where they were
        holdPins(p, prev, s.pinned, n);
    }

    static void gravity(float[] p, boolean[] pinned, int n, float step) {
        for (int v = 0; v < n; v++) {
            if (!pinned[v]) p[3 * v + 1] -= step;
        }
    }

    /**
     * 2D shape matching per triangle: the rest triangle is rotated (best rotation from the 2x2
     * covariance, i.e. the polar decomposition) and placed at the current centroid in the plane of the
     * current triangle; each corner's pull toward it, weighted by rest area, goes into acc.
     * A triangle near the body whose front faces the body is matched in the body's tangent plane with
     * its front toward the body normal instead, which turns it back over.
     *
     * @param active  #F triangles taking part, or null for all
     * @param closest #V*3 tracked body points, or null without a body
     * @param normal  #V*3 tracked body normals (read only when closest is not null)
     * @param acc     #V*3 accumulator, added to
     * @param frame   3 doubles of scratch
     */
    static void shapeMatch(ClothModel m, boolean[] active, float[] p, float[] closest, float[] normal, float unflipDistance, float[] acc, double[] frame) {
        int[] t = m.tri;
        float[] r = m.restLocal;
        float[] area = m.restArea;
        int nf = t.length / 3;
        for (int f = 0; f < nf; f++) {
            if (active != null && !active[f]) continue;
            int i0 = 3 * t[3 * f], i1 = 3 * t[3 * f + 1], i2 = 3 * t[3 * f + 2];
            double x0 = p[i0], y0 = p[i0 + 1], z0 = p[i0 + 2];
            double x1 = p[i1], y1 = p[i1 + 1], z1 = p[i1 + 2];
            double x2 = p[i2], y2 = p[i2 + 1], z2 = p[i2 + 2];
            double cx = (x0 + x1 + x2) / 3, cy = (y0 + y1 + y2) / 3, cz = (z0 + z1 + z2) / 3;
            double e1x = x1 - x0, e1y = y1 - y0, e1z = z1 - z0;
            double e2x = x2 - x0, e2y = y2 - y0, e2z = z2 - z0;
            double mx = e1y * e2z - e1z * e2y, my = e1z * e2x - e1x * e2z, mz = e1x * e2y - e1y * e2x;
            if (closest != null) {
                double bx = normal[i0] + normal[i1] + normal[i2], by = normal[i0 + 1] + normal[i1 + 1] + normal[i2 + 1], bz = normal[i0 + 2] + normal[i1 + 2] + normal[i2 + 2];
                boolean facesBody = mx * bx + my * by + mz * bz < 0 || mx * mx + my * my + mz * mz == 0;
                if (facesBody && near(p, closest, normal, i0, unflipDistance) && near(p, closest, normal, i1, unflipDistance)
                        && near(p, closest, normal, i2, unflipDistance) && bx * bx + by * by + bz * bz > 0) {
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
            int o = 6 * f;
            double r0x = r[o], r0y = r[o + 1], r1x = r[o + 2], r1y = r[o + 3], r2x = r[o + 4], r2y = r[o + 5];
            // best rotation of rest onto current: angle of (trace, antisymmetric part) of the covariance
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
            double w = area[f];
            pull(acc, i0, w, cx, cy, cz, co * r0x - si * r0y, si * r0x + co * r0y, ax, ay, az, bx, by, bz, x0, y0, z0);
            pull(acc, i1, w, cx, cy, cz, co * r1x - si * r1y, si * r1x + co * r1y, ax, ay, az, bx, by, bz, x1, y1, z1);
            pull(acc, i2, w, cx, cy, cz, co * r2x - si * r2y, si * r2x + co * r2y, ax, ay, az, bx, by, bz, x2, y2, z2);
        }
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
     * Hinge flattening per interior edge: the opposite vertices c and d are each rotated half way about
     * the hinge a-b toward the position that makes the dihedral angle 180° (c goes where the plane of
     * a, b, d continues past the hinge, at c's distance from it, and likewise d); the hinge vertices take
     * the opposite of the mean, so the correction neither translates the cloth nor inflates a closed
     * tube, and a sharp crease spreads out into a smooth bend.
     *
     * @param pairs  #B*4 (a, b, c, d)
     * @param active #V vertices taking part (a hinge with any other is skipped), or null for all
     * @param acc   #V*3 accumulator, added to
     */
    static void bend(int[] pairs, boolean[] active, float[] p, float[] acc) {
        int nb = pairs.length / 4;
        for (int e = 0; e < nb; e++) {
            if (active != null && !(active[pairs[4 * e]] && active[pairs[4 * e + 1]] && active[pairs[4 * e + 2]] && active[pairs[4 * e + 3]])) continue;
            int ia = 3 * pairs[4 * e], ib = 3 * pairs[4 * e + 1], ic = 3 * pairs[4 * e + 2], id = 3 * pairs[4 * e + 3];
            double ox = p[ia], oy = p[ia + 1], oz = p[ia + 2];
            double hx = p[ib] - ox, hy = p[ib + 1] - oy, hz = p[ib + 2] - oz;
            double hl2 = hx * hx + hy * hy + hz * hz;
            // a zero-length hinge has no axis
            if (!(hl2 > 0)) continue;
            double inv = 1 / Math.sqrt(hl2);
            hx *= inv;
            hy *= inv;
            hz *= inv;
            double cx = p[ic] - ox, cy = p[ic + 1] - oy, cz = p[ic + 2] - oz;
            double dx = p[id] - ox, dy = p[id + 1] - oy, dz = p[id + 2] - oz;
            double cp = cx * hx + cy * hy + cz * hz, dp = dx * hx + dy * hy + dz * hz;
            double ux = cx - cp * hx, uy = cy - cp * hy, uz = cz - cp * hz;
            double vx = dx - dp * hx, vy = dy - dp * hy, vz = dz - dp * hz;
            double lc = Math.sqrt(ux * ux + uy * uy + uz * uz), ld = Math.sqrt(vx * vx + vy * vy + vz * vz);
            // a wing lying on the hinge line has no direction to flatten toward
            if (!(lc > 0 && ld > 0)) continue;
            double sc = -lc / ld, sd = -ld / lc;
            // half-way corrections toward the flat positions cp*h + sc*v and dp*h + sd*u
            double gcx = 0.5 * (cp * hx + sc * vx - cx), gcy = 0.5 * (cp * hy + sc * vy - cy), gcz = 0.5 * (cp * hz + sc * vz - cz);
            double gdx = 0.5 * (dp * hx + sd * ux - dx), gdy = 0.5 * (dp * hy + sd * uy - dy), gdz = 0.5 * (dp * hz + sd * uz - dz);
            double mx = -0.5 * (gcx + gdx), my = -0.5 * (gcy + gdy), mz = -0.5 * (gcz + gdz);
            acc[ic] += (float) gcx;
            acc[ic + 1] += (float) gcy;
            acc[ic + 2] += (float) gcz;
            acc[id] += (float) gdx;
            acc[id + 1] += (float) gdy;
            acc[id + 2] += (float) gdz;
            acc[ia] += (float) mx;
            acc[ia + 1] += (float) my;
            acc[ia + 2] += (float) mz;
            acc[ib] += (float) mx;
            acc[ib + 1] += (float) my;
            acc[ib + 2] += (float) mz;
        }
    }

    /** p += weight * acc * scale per free vertex; clears acc. */
    static void apply(float[] p, float[] acc, float[] scale, float weight, boolean[] pinned, int n) {
        for (int v = 0; v < n; v++) {
            int i = 3 * v;
            if (!pinned[v]) {
                float k = weight * scale[v];
                p[i] += k * acc[i];
                p[i + 1] += k * acc[i + 1];
                p[i + 2] += k * acc[i + 2];
            }
            acc[i] = 0;
            acc[i + 1] = 0;
            acc[i + 2] = 0;
        }
    }

    static void friction(float[] p, float[] prev, float[] normal, boolean[] contact, float friction, int n) {
        for (int v = 0; v < n; v++) {
            if (!contact[v]) continue;
            int i = 3 * v;
            float dx = p[i] - prev[i], dy = p[i + 1] - prev[i + 1], dz = p[i + 2] - prev[i + 2];
            float nx = normal[i], ny = normal[i + 1], nz = normal[i + 2];
            float dn = dx * nx + dy * ny + dz * nz;
            p[i] -= friction * (dx - dn * nx);
            p[i + 1] -= friction * (dy - dn * ny);
            p[i + 2] -= friction * (dz - dn * nz);
        }
    }

    static void collide(float[] p, float[] closest, float[] normal, boolean[] pinned, boolean[] contact, float offset, float slack, int n) {
        for (int v = 0; v < n; v++) {
            int i = 3 * v;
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
