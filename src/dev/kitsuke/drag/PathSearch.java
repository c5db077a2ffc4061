package dev.kitsuke.drag;

import dev.kitsuke.cloth.EdgeGraph;
import java.util.Arrays;

/**
 * Dijkstra's shortest paths over an {@link EdgeGraph}, with edge weights the current edge lengths. One
 * instance keeps the heap for one graph and can be reused (one search at a time). Ties are broken by
 * vertex index, so the tree is the same from run to run.
 */
public final class PathSearch {
    private final EdgeGraph graph;
    /** Binary min-heap of (key, vertex); stale entries are skipped when popped. */
    private final float[] heapKey;
    private final int[] heapVertex;
    private final boolean[] settled;
    private int size;

    /** @param graph the graph to search */
    public PathSearch(EdgeGraph graph) {
        this.graph = graph;
        int capacity = graph.neighbor.length + graph.vertexCount() + 1;
        heapKey = new float[capacity];
        heapVertex = new int[capacity];
        settled = new boolean[graph.vertexCount()];
    }

    /**
     * Shortest paths from a set of sources.
     *
     * @param pos     #V*3 positions (edge weights are the distances between them)
     * @param source  #V whether a vertex is a source (distance 0)
     * @param blocked #V vertices the paths may not pass through (they are neither reached nor settled
     *                unless they are sources, and then they are not left), or null for none
     * @param dist    #V receives the path distance ({@code Float.POSITIVE_INFINITY} where unreached)
     * @param parent  #V receives the previous vertex on the path (-1 at sources and unreached ones), or null
     * @param order   #V receives the vertices in the order they were settled (nearest first), or null
     * @return the number of vertices settled (reached)
     */
    public int run(float[] pos, boolean[] source, boolean[] blocked, float[] dist, int[] parent, int[] order) {
        int n = graph.vertexCount();
        Arrays.fill(dist, Float.POSITIVE_INFINITY);
        if (parent != null) Arrays.fill(parent, -1);
        Arrays.fill(settled, false);
        size = 0;
        for (int v = 0; v < n; v++) {
            if (source[v]) {
                dist[v] = 0;
                push(0, v);
            }
        }
        int count = 0;
        int[] start = graph.start, nb = graph.neighbor;
        while (size > 0) {
            int v = heapVertex[0];
            float d = heapKey[0];
            pop();
            // a stale entry: v was settled through a shorter path already
            if (settled[v] || d > dist[v]) continue;
            settled[v] = true;
            if (order != null) order[count] = v;
            count++;
            // a blocked source is reached but not passed through
            if (blocked != null && blocked[v] && source[v]) continue;
            float vx = pos[3 * v], vy = pos[3 * v + 1], vz = pos[3 * v + 2];
            for (int k = start[v]; k < start[v + 1]; k++) {
                int w = nb[k];
                if (settled[w] || blocked != null && blocked[w]) continue;
                float dx = pos[3 * w] - vx, dy = pos[3 * w + 1] - vy, dz = pos[3 * w + 2] - vz;
                float nd = d + (float) Math.sqrt(dx * dx + dy * dy + dz * dz);
                if (nd < dist[w]) {
                    dist[w] = nd;
                    if (parent != null) parent[w] = v;
                    push(nd, w);
                }
            }
        }
        return count;
    }

    private boolean less(int i, int j) {
        return heapKey[i] < heapKey[j] || heapKey[i] == heapKey[j] && heapVertex[i] < heapVertex[j];
    }

    private void swap(int i, int j) {
        float k = heapKey[i];
        heapKey[i] = heapKey[j];
        heapKey[j] = k;
        int v = heapVertex[i];
        heapVertex[i] = heapVertex[j];
        heapVertex[j] = v;
    }

    private void push(float key, int v) {
        int i = size++;
        heapKey[i] = key;
        heapVertex[i] = v;
        while (i > 0) {
            int up = (i - 1) >> 1;
            if (!less(i, up)) break;
            swap(i, up);
            i = up;
        }
    }

    private void pop() {
        size--;
        heapKey[0] = heapKey[size];
        heapVertex[0] = heapVertex[size];
        int i = 0;
        while (true) {
            int l = 2 * i + 1, r = l + 1, m = i;
            if (l < size && less(l, m)) m = l;
            if (r < size && less(r, m)) m = r;
            if (m == i) break;
            swap(i, m);
            i = m;
        }
    }
}
