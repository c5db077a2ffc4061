package dev.kitsuke.drag;

import java.util.Arrays;

/**
 * The dependency graph of one drag (PAPER.md A2.1): the shortest-path tree over the cloth edges from the
 * grabbed vertex g, on the edge lengths at grab time, and the attenuation of the drag at every vertex.
 * Built once on grab; read-only afterwards (the arrays are exposed for the propagation kernels).
 * <ul>
 * <li>{@code order}: the first {@link #count} entries are the reached vertices, root first, each after
 *     its parent</li>
 * <li>{@code parent}: #V the previous vertex on the path from g (-1 at g and at unreached vertices)</li>
 * <li>{@code attenuation}: #V the factor the drag vector is scaled by at each vertex: with
 *     {@link PinMode#ATTENUATED}, min(1, p(v) / p(g)), p the path distance to the nearest pin (1 when
 *     no pin is reachable), and never more than at its parent, so a row of pins with gaps holds what lies
 *     behind it as a wall would; with {@link PinMode#NAIVE}, 1; 0 at pins and unreached vertices</li>
 * </ul>
 * With {@link PinMode#ATTENUATED} the paths do not pass through pins, so vertices cut off from g by a
 * row of pins are not reached and do not move.
 */
public final class DependencyTree {
    /** The grabbed vertex g. */
    public final int root;
    /** Reached vertices in propagation order (root first); only the first {@link #count} are valid. */
    public final int[] order;
    /** How many vertices were reached (0 when the grabbed vertex is pinned). */
    public final int count;
    /** #V parent on the path from the root, -1 at the root and unreached vertices. */
    public final int[] parent;
    /** #V scale of the drag vector. */
    public final float[] attenuation;
    /** Path distance from the grabbed vertex to the nearest pin (infinite without a reachable pin). */
    public final float rootPinDistance;

    private DependencyTree(int root, int[] order, int count, int[] parent, float[] attenuation, float rootPinDistance) {
        this.root = root;
        this.order = order;
        this.count = count;
        this.parent = parent;
        this.attenuation = attenuation;
        this.rootPinDistance = rootPinDistance;
    }

    /**
     * Builds the tree for a grab.
     *
     * @param search a search over the cloth's edges
     * @param pos    #V*3 current positions
     * @param pinned #V pins
     * @param root   the grabbed vertex
     * @param pins   how pins act
     * @return the tree (empty when the grabbed vertex is pinned: a pin never moves)
     */
    public static DependencyTree build(PathSearch search, float[] pos, boolean[] pinned, int root, PinMode pins) {
        int n = pinned.length;
        if (root < 0 || root >= n) throw new IllegalArgumentException("vertex " + root + " is not in 0.." + (n - 1));
        int[] order = new int[n];
        int[] parent = new int[n];
        float[] att = new float[n];
        float[] dist = new float[n];
        if (pinned[root]) {
            Arrays.fill(parent, -1);
            return new DependencyTree(root, order, 0, parent, att, 0);
        }
        boolean attenuated = pins == PinMode.ATTENUATED;
        // p(v): path distance to the nearest pin, over all edges
        float[] pinDist = new float[n];
        boolean anyPin = false;
        for (boolean b : pinned) anyPin |= b;
        if (attenuated && anyPin) search.run(pos, pinned, null, pinDist, null, null);
        else Arrays.fill(pinDist, Float.POSITIVE_INFINITY);
        // the tree from g, around the pins for the paper's pins, through them for naive ones
        boolean[] source = new boolean[n];
        source[root] = true;
        int count = search.run(pos, source, attenuated ? pinned : null, dist, parent, order);
        float pg = pinDist[root];
        for (int i = 0; i < count; i++) {
            int v = order[i];
            if (pinned[v]) continue;
            float a = attenuated && pg < Float.POSITIVE_INFINITY && pg > 0 ? Math.min(1f, pinDist[v] / pg) : 1f;
            // no more than on the way there: past the gap between two pins the drag stays as faint as in it
            att[v] = attenuated && parent[v] >= 0 ? Math.min(a, att[parent[v]]) : a;
        }
        return new DependencyTree(root, order, count, parent, att, pg);
    }
}
