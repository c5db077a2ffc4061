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
    private static final float THIRD = 1f / 3;
    /** Folds up to 45° use the plane projection; sharper ones the exact turn (the projection would shorten the wings). */
    private static final float GENTLE_FOLD_COS = 0.7071f;
    private final ClothModel model;
    private final SurfaceTracker tracker;
    private final BoneSet bones;
    private final RelaxParams params;
    /** #V*3 positions at the start of the iteration. */
    private final float[] prev;
    /** #V*3 accumulated stretch corrections. */
    private final float[] acc;
    /** #V*3 accumulated bending corrections. */
    private final float[] accBend;
    /** #F*3 unit front normals of the triangles at the start of the stretch phase (0 where degenerate). */
    private final float[] triNormal;
    /** 3 doubles of scratch for a degenerate triangle's frame. */
    private final double[] frame = new double[3];
    /** #V whether a vertex is known to be far from the body this iteration. */
    private final boolean[] far;
    /** 6 floats of scratch for a fold's exact turn. */
    private final float[] turn = new float[6];
    /** Bone capsules packed for culling, #bones*8: end a, axis b - a, radius, 1 / |b - a|^2 (0 for a point). */
    private final float[] boneSeg;
    /** Edges that may reach a bone this iteration, #E*2 (the first boneEdgeCount pairs are valid). */
    private final int[] boneEdges;
    /** Edges longer than this always go to the bone test: 2 x the longest rest edge. */
    private final float boneCull;
    /** #V clearance (distance beyond radius + margin) to the nearest capsule when last measured. */
    private final float[] boneClear;
    /** #V*3 where each vertex was when its clearance was measured. */
    private final float[] boneAt;
    /** Edges handed to the bone test in the last iteration. */
    private int lastBoneEdges;
    /** #F triangles taking part, or null for all. */
    private boolean[] activeTri;
    /** #V vertices taking part in bending and the strain limit, or null for all. */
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
        accBend = new float[model.vertexCount * 3];
        triNormal = new float[model.triangleCount() * 3];
        far = new boolean[model.vertexCount];
        java.util.List<dev.kitsuke.body.Bone> list = bones == null ? java.util.List.of() : bones.bones();
        boneSeg = new float[list.size() * 8];
        for (int b = 0; b < list.size(); b++) {
            dev.kitsuke.body.Bone bone = list.get(b);
            float dx = bone.bx() - bone.ax(), dy = bone.by() - bone.ay(), dz = bone.bz() - bone.az();
            float l2 = dx * dx + dy * dy + dz * dz;
            float[] seg = {bone.ax(), bone.ay(), bone.az(), dx, dy, dz, bone.radius(), l2 > 0 ? 1 / l2 : 0};
            System.arraycopy(seg, 0, boneSeg, 8 * b, 8);
        }
        boneEdges = new int[list.isEmpty() ? 0 : model.edges.length];
        boneClear = new float[list.isEmpty() ? 0 : model.vertexCount];
        java.util.Arrays.fill(boneClear, Float.NEGATIVE_INFINITY);
        boneAt = new float[list.isEmpty() ? 0 : model.vertexCount * 3];
        float longest = 0;
        for (float l : model.restLength) longest = Math.max(longest, l);
        boneCull = 2 * longest;
    }

    /** @return how many edges the last iteration handed to the bone test (the others cannot reach a bone) */
    public int lastBoneEdgeCount() {
        return lastBoneEdges;
    }

    /** @return the weights */
    public RelaxParams params() {
        return params;
    }

    /**
     * Restricts the stretch, bending and strain-limit phases to part of the cloth, e.g. the part a wrap
     * has placed so far. Pin the vertices outside it (their positions mean nothing yet).
     *
     * @param activeTri    #F, the triangles taking part, or null for all (the arrays are kept, not copied)
     * @param activeVertex #V, the vertices whose hinges and edges take part (in the bone test too), or null for all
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
        // gravity: every free vertex steps toward the ground; friction keeps touching ones from sliding
        gravity(p, s.pinned, onBody ? s.contact : null, s.normal, n, params.gravityStep(), params.friction());
        // stretch: each triangle pulls toward its best-fit rest shape, turned front-out where flipped
        shapeMatch(model, activeTri, p, onBody ? s.closest : null, s.normal, params.unflipDistance(), acc, triNormal, frame);
        // bending: the two wings of each interior edge turn toward a flat (180°) hinge
        bend(model.bendPairs, model.bendTris, activeVertex, triNormal, p, accBend, turn);
        // both corrections from the same positions, applied together (Jacobi)
        apply(p, acc, model.invTriWeight, params.stiffness(), accBend, model.invBendCount, params.bending(), s.pinned, n);
        // strain limit: no edge stays stretched or squeezed beyond the limit
        limitStrain(model.edges, model.restLength, params.strainLimit(), activeVertex, p, s.pinned);
        if (onBody) {
            // Skin-style tracking: walk each vertex's nearest body point along the body (not for far ones)
            track(tracker, s, params.clothOffset() + params.contactSlack(), far, n);
            // collision: a vertex closer than the offset goes back to the offset along the normal
            collide(p, s.closest, s.normal, s.pinned, far, s.contact, params.clothOffset(), params.contactSlack(), n);
        }
        if (boneSeg.length > 0) {
            // bones: points and edges out of the capsules where the surface test cannot see (thin parts);
            // only the vertices and edges that can reach a capsule are handed over
            int ne = nearBones(p, n, params.boneMargin());
            if (ne < 0) bones.pushPointsOut(p, n, params.boneMargin(), s.pinned);
            if (ne != 0) bones.pushEdgesOut(p, boneEdges, Math.abs(ne) - 1, params.boneMargin(), s.pinned);
        }
        // pins: exactly where they were
        holdPins(p, prev, s.pinned, n);
    }

    /**
     * Tracks the vertices that may be within {@code reach} of the body. A vertex that was outside, at
     * distance D from the body, when last tracked and has moved m since is at least D - m away (distance
     * to a surface is 1-Lipschitz), so while D - m > reach its collision test cannot fire and its tracked
     * point may wait: the answer is the same as tracking every vertex, for less work on loose cloth.
     * (D is the tracked distance, so this trusts the tracker as the collision step itself does.)
     *
     * @param far #V receives whether the vertex is known to be farther than reach (and was not tracked)
     */
    static void track(SurfaceTracker tracker, ClothState s, float reach, boolean[] far, int n) {
        float[] p = s.pos, at = s.trackedAt, cl = s.closest;
        for (int v = 0; v < n; v++) {
            int i = 3 * v;
            float ax = at[i] - cl[i], ay = at[i + 1] - cl[i + 1], az = at[i + 2] - cl[i + 2];
            float mx = p[i] - at[i], my = p[i + 1] - at[i + 1], mz = p[i + 2] - at[i + 2];
            float was = (float) Math.sqrt(ax * ax + ay * ay + az * az), moved = (float) Math.sqrt(mx * mx + my * my + mz * mz);
            boolean outside = ax * s.normal[i] + ay * s.normal[i + 1] + az * s.normal[i + 2] > 0;
            // only a vertex that was outside may wait (one inside must come out); 1 mm spare covers rounding
            far[v] = outside && was - moved > reach + 0.001f;
            if (far[v]) continue;
            tracker.updateOne(p, v, s.bodyTri, cl, s.normal);
            at[i] = p[i];
            at[i + 1] = p[i + 1];
            at[i + 2] = p[i + 2];
        }
    }

    /**
     * Moves each free vertex {@code step} toward -Y; a vertex touching the body keeps only (1 - friction)
     * of the step's part along the body (tangential), all of its part into the body (which the collision
     * step then takes back).
     *
     * @param contact #V touching flags, or null without a body
     * @param normal  #V*3 body normals at the tracked points (read where contact is true)
     */
    /**
     * Culls the bone tests: marks the vertices within radius + margin + {@link #boneCull} of a capsule's
     * axis ({@code far} is reused as the mark) and lists in {@link #boneEdges} the edges with a marked end
     * or longer than boneCull; the others cannot come within radius + margin of any axis (a point of an
     * edge that did would put both ends within that distance plus the edge's length). A vertex's
     * clearance is measured again only once it has moved more than its last clearance less boneCull
     * (distance is 1-Lipschitz), so settled cloth costs one distance per vertex.
     *
     * @return 0 when nothing can reach a bone; else (edge count + 1), negated when some vertex is inside a capsule
     */
    private int nearBones(float[] p, int n, float margin) {
        boolean inside = false, any = false;
        float[] seg = boneSeg;
        for (int v = 0; v < n; v++) {
            int i = 3 * v;
            float px = p[i], py = p[i + 1], pz = p[i + 2];
            float mx = px - boneAt[i], my = py - boneAt[i + 1], mz = pz - boneAt[i + 2];
            if (boneClear[v] - (float) Math.sqrt(mx * mx + my * my + mz * mz) > boneCull) {
                far[v] = false;
                continue;
            }
            float clear = Float.POSITIVE_INFINITY;
            for (int b = 0; b < seg.length; b += 8) {
                float dx = seg[b + 3], dy = seg[b + 4], dz = seg[b + 5];
                float rx = px - seg[b], ry = py - seg[b + 1], rz = pz - seg[b + 2];
                float t = Math.max(0, Math.min(1, (rx * dx + ry * dy + rz * dz) * seg[b + 7]));
                float ox = rx - t * dx, oy = ry - t * dy, oz = rz - t * dz;
                clear = Math.min(clear, (float) Math.sqrt(ox * ox + oy * oy + oz * oz) - seg[b + 6] - margin);
            }
            boneClear[v] = clear;
            boneAt[i] = px;
            boneAt[i + 1] = py;
            boneAt[i + 2] = pz;
            far[v] = clear < boneCull;
            any |= far[v];
            inside |= clear < 0;
        }
        int[] edges = model.edges;
        int count = 0;
        float cull2 = boneCull * boneCull;
        for (int e = 0; e < edges.length; e += 2) {
            int a = edges[e], b = edges[e + 1];
            // an edge to a held, unplaced vertex (outside the active part) means nothing yet
            if (activeVertex != null && !(activeVertex[a] && activeVertex[b])) continue;
            boolean take = far[a] || far[b];
            if (!take) {
                float dx = p[3 * b] - p[3 * a], dy = p[3 * b + 1] - p[3 * a + 1], dz = p[3 * b + 2] - p[3 * a + 2];
                take = dx * dx + dy * dy + dz * dz > cull2;
            }
            if (take) {
                boneEdges[2 * count] = a;
                boneEdges[2 * count + 1] = b;
                count++;
            }
        }
        lastBoneEdges = count;
        if (!any && count == 0) return 0;
        return inside ? -(count + 1) : count + 1;
    }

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
