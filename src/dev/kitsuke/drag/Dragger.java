package dev.kitsuke.drag;

import dev.kitsuke.body.Body;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.CreaseMender;
import dev.kitsuke.cloth.EdgeGraph;
import dev.kitsuke.cloth.Relaxer;

/**
 * Drags a dressed garment (PAPER.md A2): {@link #grab} builds the {@link DependencyTree} from the grabbed
 * vertex; each {@link #moveTo} is one mouse event: the drag vector that takes the grabbed vertex to the
 * cursor is propagated over the garment by the {@link DragMode} and then the cloth relaxes for
 * {@link #relaxIterations()} iterations (A2.3), the grabbed vertex held at the cursor meanwhile.
 * Pinned vertices never move.
 * <p>
 * An instance keeps the scratch for one {@link ClothModel}; a move allocates nothing. Not thread-safe.
 */
public final class Dragger {
    /**
     * Relaxation iterations between two drag events unless the caller says otherwise: enough that a
     * 5 mm event leaves no visible stretch behind, few enough for a 10k-vertex garment to follow the mouse.
     */
    public static final int DEFAULT_RELAX_ITERATIONS = 5;
    /**
     * Relaxation iterations at mouse-up ({@link #release(ClothState)}), the grabbed vertex still held: the
     * events' few iterations leave edges chorded through the curved parts the drag slid the cloth over
     * (at 1 cm edges, 8 edges through the shoulders after a 10 cm drag down; none after 50 more).
     */
    public static final int SETTLE_ITERATIONS = 50;
    /**
     * Relaxation iterations after those, the grabbed vertex let go: where the drag stretched the cloth
     * (a neckline dragged down onto the wider chest, a garment pulled against pins) it springs back,
     * while friction keeps the rest where the drag put it.
     */
    public static final int LET_GO_ITERATIONS = 30;

    private final ClothModel model;
    private final Relaxer relaxer;
    private final int relaxIterations;
    private final PathSearch search;
    /** #V*3 drag vectors of the current event. */
    private final float[] vec;
    /** #V*3 cloth vertex normals, for {@link DragMode#CLOTH_SURFACE}. */
    private final float[] clothNormal;
    /** #V*3 the turned vectors before they are laid onto the tangent planes. */
    private final float[] carried;
    /** #V*2 headings of the propagation. */
    private final float[] heading;
    private DependencyTree tree;
    private DragMode mode;

    /**
     * @param model           the cloth
     * @param relaxer         the relaxer of that cloth on its body (runs between events)
     * @param relaxIterations relaxation iterations after each event, &gt;= 0
     */
    public Dragger(ClothModel model, Relaxer relaxer, int relaxIterations) {
        if (relaxIterations < 0) throw new IllegalArgumentException("relaxation iterations must be >= 0, not " + relaxIterations);
        this.model = model;
        this.relaxer = relaxer;
        this.relaxIterations = relaxIterations;
        search = new PathSearch(EdgeGraph.of(model));
        vec = new float[model.vertexCount * 3];
        clothNormal = new float[model.vertexCount * 3];
        carried = new float[model.vertexCount * 3];
        heading = new float[model.vertexCount * 2];
    }

    /**
     * A dragger relaxing {@value #DEFAULT_RELAX_ITERATIONS} iterations between events.
     *
     * @param model   the cloth
     * @param relaxer its relaxer
     */
    public Dragger(ClothModel model, Relaxer relaxer) {
        this(model, relaxer, DEFAULT_RELAX_ITERATIONS);
    }

    /** @return the relaxation iterations after each event */
    public int relaxIterations() {
        return relaxIterations;
    }

    /**
     * Mouse-down on a cloth vertex: builds the dependency graph on the current positions and pins.
     * Tracks the state first when it is not tracked (the surface drag follows the tracked body normals).
     *
     * @param s      the garment's state
     * @param vertex the grabbed vertex
     * @param mode   how the drag moves the cloth
     * @param pins   how pins act
     * @return the tree (empty when the vertex is pinned: then the drag moves nothing)
     */
    public DependencyTree grab(ClothState s, int vertex, DragMode mode, PinMode pins) {
        if (s.vertexCount() != model.vertexCount) throw new IllegalArgumentException("state has " + s.vertexCount() + " vertices, model " + model.vertexCount);
        if (!s.tracked()) relaxer.track(s);
        this.mode = mode;
        tree = DependencyTree.build(search, s.pos, s.pinned, vertex, pins);
        return tree;
    }

    /** @return whether a grab is in progress */
    public boolean dragging() {
        return tree != null;
    }

    /** @return the current tree, or null when not dragging */
    public DependencyTree tree() {
        return tree;
    }

    /** The drag ends where it is, without settling (the positions stay), e.g. when it is abandoned. */
    public void release() {
        tree = null;
        mode = null;
    }

    /**
     * Mouse-up: the cloth settles for {@value #SETTLE_ITERATIONS} iterations with the grabbed vertex
     * still held where the user let go, then {@value #LET_GO_ITERATIONS} with it free, and on a body
     * {@link CreaseMender} turns back the folds and lifts the edges the drag left through the body (none
     * of this when the dragger relaxes 0 iterations between events); then the drag ends.
     *
     * @param s the state given to {@link #grab}
     */
    public void release(ClothState s) {
        if (tree != null && relaxIterations > 0) {
            relaxHolding(s, SETTLE_ITERATIONS);
            // let go: what the held point kept stretched springs back
            relaxer.relax(s, LET_GO_ITERATIONS);
            // folds and cuts the drag left in creases
            Body body = relaxer.body();
            if (body != null) CreaseMender.mend(model, s, body, relaxer, relaxer.params().clothOffset(), CreaseMender.ROUNDS, CreaseMender.ITERATIONS);
        }
        release();
    }

    /** Relaxes with the grabbed vertex held where the drag put it (the cursor is there). */
    private void relaxHolding(ClothState s, int iterations) {
        if (tree.count == 0) {
            relaxer.relax(s, iterations);
            return;
        }
        boolean was = s.pinned[tree.root];
        s.pinned[tree.root] = true;
        relaxer.relax(s, iterations);
        s.pinned[tree.root] = was;
    }

    /**
     * One mouse event: moves the grabbed vertex to (x, y, z), the rest of the cloth by the mode, then relaxes.
     *
     * @param s the state given to {@link #grab}
     * @param x target of the grabbed vertex, metres
     * @param y target
     * @param z target
     */
    public void moveTo(ClothState s, float x, float y, float z) {
        if (tree == null) throw new IllegalStateException("moveTo without grab");
        int r = 3 * tree.root;
        moveBy(s, x - s.pos[r], y - s.pos[r + 1], z - s.pos[r + 2]);
    }

    /**
     * One mouse event by a drag vector: propagation by the mode, then relaxation with the grabbed vertex
     * held where the vector took it.
     *
     * @param s  the state given to {@link #grab}
     * @param dx drag vector, metres
     * @param dy drag vector
     * @param dz drag vector
     */
    public void moveBy(ClothState s, float dx, float dy, float dz) {
        propagate(s, dx, dy, dz);
        // the grabbed vertex stays under the cursor while the rest relaxes
        relaxHolding(s, relaxIterations);
    }

    /**
     * The propagation of one event alone, without relaxation.
     *
     * @param s  the state given to {@link #grab}
     * @param dx drag vector, metres
     * @param dy drag vector
     * @param dz drag vector
     */
    public void propagate(ClothState s, float dx, float dy, float dz) {
        if (tree == null) throw new IllegalStateException("drag without grab");
        if (tree.count == 0) return;
        float[] p = s.pos;
        switch (mode) {
            case VERTEX -> {
                int r = 3 * tree.root;
                p[r] += dx;
                p[r + 1] += dy;
                p[r + 2] += dz;
            }
            case RIGID -> {
                for (int v = 0; v < model.vertexCount; v++) {
                    if (s.pinned[v]) continue;
                    p[3 * v] += dx;
                    p[3 * v + 1] += dy;
                    p[3 * v + 2] += dz;
                }
            }
            case SURFACE -> {
                // turned by the body normals at the tracked points (Fig. 10 left)
                DragPropagator.propagate(tree, s.normal, dx, dy, dz, carried, heading, vec);
                DragPropagator.apply(tree, vec, s.pinned, p);
            }
            case CLOTH_SURFACE -> {
                // turned by the cloth's own normals (Fig. 10 right)
                DragPropagator.clothNormals(model, p, clothNormal);
                DragPropagator.propagate(tree, clothNormal, dx, dy, dz, carried, heading, vec);
                DragPropagator.apply(tree, vec, s.pinned, p);
            }
        }
    }
}
