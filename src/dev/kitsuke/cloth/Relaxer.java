package dev.kitsuke.cloth;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.SurfaceTracker;

/**
 * The velocity-free cloth solver of PAPER.md A3: each iteration moves the vertices directly, phase by
 * phase, in a fixed order (gravity damped by friction where the cloth touches the body, shape matching
 * with un-flipping, bending, strain limit, Skin-style collision, bones, pins; the kernels are
 * {@link VertexMover}, {@link ShapeMatcher}, {@link HingeFlattener} and {@link StrainLimiter}). The
 * stretch and bending phases are Jacobi steps: every triangle (edge) adds its correction into a
 * per-vertex accumulator in index order, then each vertex moves by the weighted mean, so the result
 * does not depend on a sweep order and is bit-identical from run to run.
 * <p>
 * An instance holds the scratch arrays for one {@link ClothModel}; {@link #iterate} allocates nothing.
 * Given {@link SolverThreads}, the stretch, bending and collision phases run on its threads
 * ({@link ParallelPhases}), with the same result bit for bit. Not thread-safe: use one per thread.
 */
public final class Relaxer {
    /** A vertex counts as near a bone within this many boneCull of it (1 with a little spare for rounding). */
    private static final float NEAR_SPARE = 1.001f;
    private final ClothModel model;
    private final SurfaceTracker tracker;
    private final BoneSet bones;
    private final RelaxParams params;
    /** #V*3 positions of the pinned vertices at the start of the iteration. */
    private final float[] held;
    /** #V*3 accumulated stretch corrections. */
    private final float[] acc;
    /** #V*3 accumulated bending corrections. */
    private final float[] accBend;
    /** #F*3 unit front normals of the triangles at the start of the stretch phase (0 where degenerate). */
    private final float[] triNormal;
    /** Scratch lanes of the stretch phase. */
    private final ShapeMatcher.Scratch lanes;
    /** #V whether a vertex is known to be far from the body this iteration. */
    private final boolean[] far;
    /** 6 floats of scratch for a fold's exact turn. */
    private final float[] turn = new float[6];
    /** Bone capsules packed for culling, #bones*8: end a, axis b - a, radius, 1 / |b - a|^2 (0 for a point). */
    private final float[] boneSeg;
    /** Edges that may reach a bone this iteration, #E*2 (the first boneEdgeCount pairs are valid). */
    private final int[] boneEdges;
    /** #E bones each listed edge is tested against (bit b for bone b; all for a long edge), parallel to boneEdges. */
    private final int[] boneEdgeMask;
    /** #V bones within boneCull of each vertex when its clearance was last measured (bit b for bone b). */
    private final int[] boneNear;
    /** #bones squared distance from each bone's axis within which a vertex is near it (radius + margin + boneCull, with spare). */
    private final float[] boneNearReach2;
    /** Edges longer than this always go to the bone test: 2 x the longest rest edge. */
    private final float boneCull;
    /** The longest rest edge. */
    private final float longestRest;
    /** #V how far the strain limit moved each vertex in this iteration (with bones; cleared by the bone test). */
    private final float[] travel;
    /** #V clearance (distance beyond radius + margin) to the nearest capsule when last measured. */
    private final float[] boneClear;
    /** #V*3 where each vertex was when its clearance was measured. */
    private final float[] boneAt;
    /**
     * With slackGravity, the strain, as a fraction of the strain limit, beyond which an edge carries the
     * vertex below it (1 % at the default limit): above rounding and the cloth's own give, below the limit.
     */
    static final float TAUT = 0.2f;
    /** #V whether each vertex hung from a stretched edge after the last iteration's strain limit (with slackGravity). */
    private final boolean[] taut;
    /** Edges handed to the bone test in the last iteration. */
    private int lastBoneEdges;
    /** #F triangles taking part, or null for all. */
    private boolean[] activeTri;
    /** #V vertices taking part in bending and the strain limit, or null for all. */
    private boolean[] activeVertex;
    /** The phases split over threads, or null to run them on the caller's thread alone. */
    private final ParallelPhases parallel;

    /**
     * @param model  the cloth
     * @param body   the body to keep the cloth outside of, or null for cloth in free space
     * @param bones  bone capsules to keep the cloth edges out of, or null for none
     * @param params the weights
     */
    public Relaxer(ClothModel model, Body body, BoneSet bones, RelaxParams params) {
        this(model, body, bones, params, null);
    }

    /**
     * @param model   the cloth
     * @param body    the body to keep the cloth outside of, or null for cloth in free space
     * @param bones   bone capsules to keep the cloth edges out of, or null for none
     * @param params  the weights
     * @param threads threads to run the iterations on (the caller's among them), or null (or a team of 1)
     *                for the caller's alone; the result is the same either way
     */
    public Relaxer(ClothModel model, Body body, BoneSet bones, RelaxParams params, SolverThreads threads) {
        this.model = model;
        this.tracker = body == null ? null : new SurfaceTracker(body);
        this.bones = bones;
        this.params = params;
        held = new float[model.vertexCount * 3];
        acc = new float[model.vertexCount * 3];
        accBend = new float[model.vertexCount * 3];
        triNormal = new float[model.triangleCount() * 3];
        far = new boolean[model.vertexCount];
        lanes = new ShapeMatcher.Scratch(model);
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
        boneEdgeMask = new int[list.isEmpty() ? 0 : model.edges.length / 2];
        boneNear = new int[list.isEmpty() ? 0 : model.vertexCount];
        boneClear = new float[list.isEmpty() ? 0 : model.vertexCount];
        java.util.Arrays.fill(boneClear, Float.NEGATIVE_INFINITY);
        boneAt = new float[list.isEmpty() ? 0 : model.vertexCount * 3];
        float longest = 0;
        for (float l : model.restLength) longest = Math.max(longest, l);
        longestRest = longest;
        boneCull = 2 * longest;
        boneNearReach2 = new float[list.size()];
        for (int b = 0; b < list.size(); b++) {
            float reach = list.get(b).radius() + params.boneMargin() + NEAR_SPARE * boneCull;
            boneNearReach2[b] = reach * reach;
        }
        travel = new float[model.vertexCount];
        taut = new boolean[params.slackGravity() ? model.vertexCount : 0];
        parallel = threads == null || threads.count() < 2 ? null : new ParallelPhases(model, body, threads, lanes, tracker);
    }

    /** @return how many edges the last iteration handed to the bone test (the others cannot reach a bone) */
    public int lastBoneEdgeCount() {
        return lastBoneEdges;
    }

    /** @return the weights */
    public RelaxParams params() {
        return params;
    }

    /** @return the bone capsules the cloth is kept out of, or null for none */
    public BoneSet bones() {
        return bones;
    }

    /** @return the body the cloth is kept outside of, or null for cloth in free space */
    public Body body() {
        return tracker == null ? null : tracker.body();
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
        // gravity: every free vertex steps toward the ground (with slackGravity, the slack ones only); friction
        // keeps touching ones from sliding; pins are noted
        VertexMover.gravity(p, s.pinned, onBody ? s.contact : null, s.normal, n, params.gravityStep(), params.friction(), held,
                params.slackGravity() ? taut : null);
        if (parallel != null) {
            // the same three phases on the threads
            parallel.stretchBendAndMove(s, params, activeTri, activeVertex, onBody, triNormal, acc, accBend);
        } else {
            // stretch: each triangle pulls toward its best-fit rest shape, turned front-out where flipped
            ShapeMatcher.match(model, activeTri, p, onBody ? s.closest : null, s.normal, params.unflipDistance(), acc, triNormal, lanes);
            // bending: the two wings of each interior edge turn toward a flat (180°) hinge
            HingeFlattener.flatten(model.bendPairs, model.bendTris, activeVertex, triNormal, p, accBend, turn);
            // both corrections from the same positions, applied together (Jacobi)
            VertexMover.apply(p, acc, model.invTriWeight, params.stiffness(), accBend, model.invBendCount, params.bending(), s.pinned, n);
        }
        // strain limit: no edge stays stretched or squeezed beyond the limit
        // (with bones, noting how far each vertex moves, for the bone test's bound on edge lengths)
        StrainLimiter.limit(model.edges, model.restLength, params.strainLimit(), activeVertex, p, s.pinned, boneSeg.length > 0 ? travel : null);
        // with slackGravity: which vertices are taut for the next iteration's gravity
        if (params.slackGravity()) StrainLimiter.markTaut(model.edges, model.restLength, activeVertex, p, TAUT * params.strainLimit(), taut);
        constrain(s, p, n);
    }

    /**
     * Settles the strain: passes of the strain limit at {@code limit} alone, each followed by the
     * collision, bones and pins of {@link #iterate} (no gravity, shape matching or bending), until a pass
     * finds no edge beyond the limit or the passes are done. The relaxation's single Gauss-Seidel pass per
     * iteration leaves edges beyond the limit where the other phases keep pulling (a knot where seams
     * meet); run to convergence, the limit takes them back, the cloth giving way as cloth without bending
     * stiffness would. Tracks the state first when it is not tracked yet.
     *
     * @param s      the state to settle (a state of this relaxer's model)
     * @param limit  strain bound, e.g. 0.08 for at most 8 % either way
     * @param passes passes at most
     * @return the edges the last pass found beyond the limit (0 when settled before the last pass)
     */
    public int settle(ClothState s, float limit, int passes) {
        if (s.vertexCount() != model.vertexCount) throw new IllegalArgumentException("state has " + s.vertexCount() + " vertices, model " + model.vertexCount);
        int n = model.vertexCount, beyond = 0;
        float[] p = s.pos;
        if (tracker != null && !s.tracked()) track(s);
        for (int pass = 0; pass < passes; pass++) {
            VertexMover.notePins(p, s.pinned, n, held);
            beyond = StrainLimiter.limit(model.edges, model.restLength, limit, activeVertex, p, s.pinned, boneSeg.length > 0 ? travel : null);
            if (beyond == 0) break;
            constrain(s, p, n);
        }
        return beyond;
    }

    /** The phases that keep the cloth where it may be: collision, bones, pins (the pinned positions are in held). */
    private void constrain(ClothState s, float[] p, int n) {
        float pushed = 0;
        if (tracker != null) {
            // Skin-style tracking of each vertex's nearest body point (not for far ones), then collision:
            // a vertex closer than the offset goes back to the offset along the normal
            pushed = parallel != null ? parallel.trackAndCollide(s, params, far) : trackAndCollide(tracker, s, params, far, n);
        }
        if (boneSeg.length > 0) {
            // bones: points and edges out of the capsules where the surface test cannot see (thin parts);
            // only the vertices and edges that can reach a capsule are handed over
            int ne = nearBones(p, n, params.boneMargin(), pushed);
            if (ne < 0) bones.pushPointsOut(p, n, params.boneMargin(), s.pinned);
            if (ne != 0) bones.pushEdgesOut(p, boneEdges, boneEdgeMask, Math.abs(ne) - 1, params.boneMargin(), s.pinned);
        }
        // pins: exactly where they were
        VertexMover.holdPins(p, held, s.pinned, n);
    }

    /**
     * Tracks the vertices that may be within reach (clothOffset + contactSlack) of the body and projects
     * them out of it ({@link VertexMover#collide}). A vertex that was outside, at distance D from the
     * body, when last tracked and has moved m since is at least D - m away (distance to a surface is
     * 1-Lipschitz), so while D - m > reach its collision test cannot fire and its tracked point may wait:
     * the answer is the same as tracking every vertex, for less work on loose cloth. (D is the tracked
     * distance, so this trusts the tracker as the collision step itself does.)
     *
     * @param far #V receives whether the vertex is known to be farther than reach (and was not tracked)
     * @return the farthest the collision moved a vertex
     */
    static float trackAndCollide(SurfaceTracker tracker, ClothState s, RelaxParams params, boolean[] far, int n) {
        return (float) Math.sqrt(trackAndCollide(tracker, s, params, far, 0, n));
    }

    /**
     * {@link #trackAndCollide(SurfaceTracker, ClothState, RelaxParams, boolean[], int)} of vertices v0..v1-1.
     *
     * @return the largest squared distance the collision moved one of them
     */
    static float trackAndCollide(SurfaceTracker tracker, ClothState s, RelaxParams params, boolean[] far, int v0, int v1) {
        float[] p = s.pos, at = s.trackedAt, cl = s.closest, nr = s.normal;
        float offset = params.clothOffset(), slack = params.contactSlack();
        // 1 mm spare covers rounding
        float wait = offset + slack + 0.001f, pushed = 0;
        for (int v = v0; v < v1; v++) {
            int i = 3 * v;
            float ax = at[i] - cl[i], ay = at[i + 1] - cl[i + 1], az = at[i + 2] - cl[i + 2];
            // only a vertex that was outside may wait (one inside must come out)
            if (ax * nr[i] + ay * nr[i + 1] + az * nr[i + 2] > 0) {
                float margin = (float) Math.sqrt(ax * ax + ay * ay + az * az) - wait;
                float mx = p[i] - at[i], my = p[i + 1] - at[i + 1], mz = p[i + 2] - at[i + 2];
                if (margin > 0 && mx * mx + my * my + mz * mz < margin * margin) {
                    far[v] = true;
                    s.contact[v] = false;
                    continue;
                }
            }
            far[v] = false;
            tracker.updateOne(p, v, s.bodyTri, cl, nr);
            at[i] = p[i];
            at[i + 1] = p[i + 1];
            at[i + 2] = p[i + 2];
            pushed = Math.max(pushed, VertexMover.collide(p, cl, nr, s.pinned, s.contact, offset, slack, v));
        }
        return pushed;
    }

    /**
     * Culls the bone tests: marks the vertices within radius + margin + {@link #boneCull} of a capsule's
     * axis ({@code far} is reused as the mark) and lists in {@link #boneEdges} the edges with a marked end
     * or longer than boneCull; the others cannot come within radius + margin of any axis (a point of an
     * edge that did would put both ends within that distance plus the edge's length). A vertex's
     * clearance is measured again only once it has moved more than its last clearance less boneCull
     * (distance is 1-Lipschitz), so settled cloth costs one distance per vertex. When no vertex is
     * marked, only an edge longer than 2 boneCull could reach a capsule (both ends are more than
     * boneCull from the point that does), so when no edge can be that long the edges are not looked at.
     * The bound: an edge the bone test may push (one with an active, free end) was at most
     * 1 + strainLimit times its rest length when the strain limit looked at it, and since then each of
     * its ends has moved at most its {@link #travel} plus the largest collision push.
     * Each listed edge carries the bones it is tested against ({@link #boneEdgeMask}): for an edge no
     * longer than boneCull, those within boneCull of one of its ends (one it could reach is within that of
     * both), for a longer one every bone.
     *
     * @param pushed the farthest the collision moved a vertex in this iteration
     * @return 0 when nothing can reach a bone; else (edge count + 1), negated when some vertex is inside a capsule
     */
    private int nearBones(float[] p, int n, float margin, float pushed) {
        boolean inside = false, any = false;
        float[] seg = boneSeg;
        float most = 0;
        for (int v = 0; v < n; v++) {
            int i = 3 * v;
            most = Math.max(most, travel[v]);
            travel[v] = 0;
            float px = p[i], py = p[i + 1], pz = p[i + 2];
            float mx = px - boneAt[i], my = py - boneAt[i + 1], mz = pz - boneAt[i + 2];
            float spare = boneClear[v] - boneCull;
            if (spare > 0 && mx * mx + my * my + mz * mz < spare * spare) {
                far[v] = false;
                continue;
            }
            float clear = Float.POSITIVE_INFINITY;
            int near = 0;
            for (int b = 0; b < seg.length; b += 8) {
                float dx = seg[b + 3], dy = seg[b + 4], dz = seg[b + 5];
                float rx = px - seg[b], ry = py - seg[b + 1], rz = pz - seg[b + 2];
                float t = Math.max(0, Math.min(1, (rx * dx + ry * dy + rz * dz) * seg[b + 7]));
                float ox = rx - t * dx, oy = ry - t * dy, oz = rz - t * dz;
                float d2 = ox * ox + oy * oy + oz * oz, reach = seg[b + 6] + margin, bound = clear + reach;
                if (d2 <= boneNearReach2[b >> 3]) near |= 1 << (b >> 3);
                // the square root only where this bone may be the nearest
                if (d2 < bound * bound) clear = Math.min(clear, (float) Math.sqrt(d2) - seg[b + 6] - margin);
            }
            boneNear[v] = near;
            boneClear[v] = clear;
            boneAt[i] = px;
            boneAt[i + 1] = py;
            boneAt[i + 2] = pz;
            far[v] = clear < boneCull;
            any |= far[v];
            inside |= clear < 0;
        }
        // a little spare for the rounding of the bound
        float longest = (1 + params.strainLimit()) * longestRest + 2 * (most + pushed);
        if (!any && longest * 1.001f < 2 * boneCull) {
            lastBoneEdges = 0;
            return 0;
        }
        int[] edges = model.edges;
        int count = 0;
        float cull2 = boneCull * boneCull;
        for (int e = 0; e < edges.length; e += 2) {
            int a = edges[e], b = edges[e + 1];
            // an edge to a held, unplaced vertex (outside the active part) means nothing yet
            if (activeVertex != null && !(activeVertex[a] && activeVertex[b])) continue;
            float dx = p[3 * b] - p[3 * a], dy = p[3 * b + 1] - p[3 * a + 1], dz = p[3 * b + 2] - p[3 * a + 2];
            boolean longEdge = dx * dx + dy * dy + dz * dz > cull2;
            if (far[a] || far[b] || longEdge) {
                // a short edge can reach only a bone within boneCull of both its ends; a long one, any
                boneEdges[2 * count] = a;
                boneEdges[2 * count + 1] = b;
                boneEdgeMask[count] = longEdge || boneSeg.length > 8 * 32 ? -1 : boneNear[a] | boneNear[b];
                count++;
            }
        }
        lastBoneEdges = count;
        if (!any && count == 0) return 0;
        return inside ? -(count + 1) : count + 1;
    }
}
