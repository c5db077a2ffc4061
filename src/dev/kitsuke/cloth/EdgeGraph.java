package dev.kitsuke.cloth;

/**
 * The cloth's edges as a vertex adjacency list (CSR), built once per {@link ClothModel}. Immutable.
 * <ul>
 * <li>{@code start}: #V+1 offsets; the neighbours of v are {@code neighbor[start[v] .. start[v+1])}</li>
 * <li>{@code neighbor}: #E*2 neighbour vertices, in edge order (so searches over it are deterministic)</li>
 * </ul>
 */
public final class EdgeGraph {
    /** #V+1 offsets into {@link #neighbor}. */
    public final int[] start;
    /** #E*2 neighbours. */
    public final int[] neighbor;

    /**
     * @param vertexCount #V
     * @param edges       #E*2 vertex pairs
     */
    public EdgeGraph(int vertexCount, int[] edges) {
        start = new int[vertexCount + 1];
        for (int i : edges) start[i + 1]++;
        for (int v = 0; v < vertexCount; v++) start[v + 1] += start[v];
        neighbor = new int[edges.length];
        int[] fill = new int[vertexCount];
        for (int e = 0; e < edges.length / 2; e++) {
            int a = edges[2 * e], b = edges[2 * e + 1];
            neighbor[start[a] + fill[a]++] = b;
            neighbor[start[b] + fill[b]++] = a;
        }
    }

    /**
     * @param model the cloth
     * @return the graph of its edges
     */
    public static EdgeGraph of(ClothModel model) {
        return new EdgeGraph(model.vertexCount, model.edges);
    }

    /** @return #V */
    public int vertexCount() {
        return start.length - 1;
    }
}
