package dev.kitsuke.cloth;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfaceTracker;
import java.util.function.IntConsumer;

/**
 * The stretch, bending and collision phases of a {@link Relaxer} iteration, each split into parts that
 * the threads of a {@link SolverThreads} team run together ({@value #PARTS_PER_THREAD} a thread, so a
 * thread that starts late leaves its share to the others), with the same result as the serial phases
 * bit for bit, whatever the parts and the threads. Part k
 * takes the k-th range of triangles (of hinges); a vertex whose triangles (hinges) all lie in one part
 * takes its corrections into the accumulators as in the serial phase. A vertex shared by two parts would
 * have two threads adding into it, so its corrections go into slots of their triangles (hinges) instead,
 * and it adds them up afterwards in the order the accumulator would have ({@link VertexMover#gather}).
 * Tracking and collision are per vertex already, each part with a tracker of its own. Allocation-free
 * after construction.
 */
final class ParallelPhases {
    /** Parts per thread of the team. */
    static final int PARTS_PER_THREAD = 2;
    private final ClothModel model;
    private final SolverThreads threads;
    private final int parts;
    /** #V+1 and #F*3: each vertex's corners (3f + k), ascending. */
    private final int[] cornerStart, corners;
    /** #V+1 and #B*4: each vertex's hinges (4e + its role among a, b, c, d), ascending. */
    private final int[] hingeStart, hingeRefs;
    /** #F*9 stretch pulls and #B*9 bending corrections. */
    private final float[] triSlots, hingeSlots;
    /** #B whether each hinge wrote slots. */
    private final boolean[] hingeDone;
    /** #V whether a vertex's triangles (hinges) lie in more than one part. */
    private final boolean[] sharedS, sharedB;
    private final ShapeMatcher.Scratch[] lanes;
    private final float[][] turn;
    private final SurfaceTracker[] trackers;
    /** Per part: the largest squared distance the collision moved a vertex. */
    private final float[] pushed;
    private final IntConsumer stretch = this::stretchPart, bend = this::bendPart, move = this::movePart, collide = this::collidePart;
    // the arguments of the phase being run
    private ClothState state;
    private RelaxParams params;
    private boolean[] activeTri, activeVertex, far;
    private float[] triN, acc, accBend;
    private boolean onBody;

    /**
     * @param model   the cloth
     * @param body    the body, or null
     * @param threads the team (2 threads or more)
     * @param lanes   the relaxer's own lanes, for part 0 (the others get lanes sharing its rest shapes)
     * @param tracker the relaxer's tracker, for part 0, or null without a body
     */
    ParallelPhases(ClothModel model, Body body, SolverThreads threads, ShapeMatcher.Scratch lanes, SurfaceTracker tracker) {
        this.model = model;
        this.threads = threads;
        parts = PARTS_PER_THREAD * threads.count();
        int nv = model.vertexCount, nf = model.triangleCount(), nb = model.bendPairs.length / 4;
        cornerStart = new int[nv + 1];
        corners = new int[3 * nf];
        bucket(model.tri, cornerStart, corners);
        hingeStart = new int[nv + 1];
        hingeRefs = new int[4 * nb];
        bucket(model.bendPairs, hingeStart, hingeRefs);
        triSlots = new float[9 * nf];
        hingeSlots = new float[9 * nb];
        hingeDone = new boolean[nb];
        sharedS = shared(model.tri, 3, ShapeMatcher.BLOCK, ShapeMatcher.blocks(model), nv);
        sharedB = shared(model.bendPairs, 4, 1, nb, nv);
        this.lanes = new ShapeMatcher.Scratch[parts];
        turn = new float[parts][6];
        trackers = new SurfaceTracker[parts];
        for (int k = 0; k < parts; k++) {
            this.lanes[k] = k == 0 ? lanes : new ShapeMatcher.Scratch(lanes);
            trackers[k] = tracker == null ? null : k == 0 ? tracker : new SurfaceTracker(tracker);
        }
        pushed = new float[parts];
    }

    /**
     * Which vertices belong to items of more than one part, with items (of size per vertices each) in
     * units of unit items, part k taking units from(k) .. from(k+1)-1.
     */
    private boolean[] shared(int[] items, int size, int unit, int units, int nv) {
        int[] part = new int[nv];
        java.util.Arrays.fill(part, -1);
        boolean[] shared = new boolean[nv];
        for (int k = 0; k < parts; k++) {
            int end = Math.min(items.length, from(k + 1, units) * unit * size);
            for (int i = from(k, units) * unit * size; i < end; i++) {
                int v = items[i];
                if (part[v] >= 0 && part[v] != k) shared[v] = true;
                part[v] = k;
            }
        }
        return shared;
    }

    /** Buckets the indices i of vertex list items[i] by vertex, ascending: start #V+1, dest #items. */
    private static void bucket(int[] items, int[] start, int[] dest) {
        for (int v : items) start[v + 1]++;
        for (int v = 0; v + 1 < start.length; v++) start[v + 1] += start[v];
        int[] fill = start.clone();
        for (int i = 0; i < items.length; i++) dest[fill[items[i]]++] = i;
    }

    /**
     * Shape matching, bending and applying both, as {@link ShapeMatcher#match}, {@link HingeFlattener#flatten}
     * and {@link VertexMover#apply} do.
     */
    void stretchBendAndMove(ClothState s, RelaxParams params, boolean[] activeTri, boolean[] activeVertex, boolean onBody, float[] triN,
                            float[] acc, float[] accBend) {
        this.acc = acc;
        this.accBend = accBend;
        this.state = s;
        this.params = params;
        this.activeTri = activeTri;
        this.activeVertex = activeVertex;
        this.onBody = onBody;
        this.triN = triN;
        threads.run(parts, stretch);
        threads.run(parts, bend);
        threads.run(parts, move);
    }

    /**
     * Tracking and collision of every vertex, as {@link Relaxer#trackAndCollide} does.
     *
     * @return the farthest the collision moved a vertex
     */
    float trackAndCollide(ClothState s, RelaxParams params, boolean[] far) {
        this.state = s;
        this.params = params;
        this.far = far;
        threads.run(parts, collide);
        float most = 0;
        for (float d : pushed) most = Math.max(most, d);
        return (float) Math.sqrt(most);
    }

    private int from(int k, int n) {
        return (int) ((long) k * n / parts);
    }

    private void stretchPart(int k) {
        int nb = ShapeMatcher.blocks(model);
        ClothState s = state;
        ShapeMatcher.match(model, activeTri, s.pos, onBody ? s.closest : null, s.normal, params.unflipDistance(), from(k, nb), from(k + 1, nb),
                acc, triSlots, sharedS, triN, lanes[k]);
    }

    private void bendPart(int k) {
        int nb = hingeDone.length;
        HingeFlattener.flatten(model.bendPairs, model.bendTris, activeVertex, triN, state.pos, from(k, nb), from(k + 1, nb), accBend,
                hingeSlots, hingeDone, sharedB, turn[k]);
    }

    private void movePart(int k) {
        int nv = model.vertexCount;
        VertexMover.gather(state.pos, acc, sharedS, cornerStart, corners, triSlots, activeTri, model.invTriWeight, params.stiffness(), accBend,
                sharedB, hingeStart, hingeRefs, hingeSlots, hingeDone, model.invBendCount, params.bending(), state.pinned, from(k, nv),
                from(k + 1, nv));
    }

    private void collidePart(int k) {
        int nv = model.vertexCount;
        pushed[k] = Relaxer.trackAndCollide(trackers[k], state, params, far, from(k, nv), from(k + 1, nv));
    }
}
