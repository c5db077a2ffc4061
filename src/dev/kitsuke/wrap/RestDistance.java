package dev.kitsuke.wrap;

import dev.kitsuke.mesh.MeshTopology;
import java.util.Arrays;
import java.util.PriorityQueue;

/**
 * Shortest-path distance over the cloth's edges, measured in rest (pattern) lengths.
 */
final class RestDistance {
    private RestDistance() {
    }

    /**
     * Dijkstra from a set of source vertices.
     *
     * @param tri      #F*3 triangles
     * @param cornerUv #F*6 rest corner coordinates
     * @param topo     the topology of {@code tri}
     * @param source   #V, the vertices at distance 0
     * @param dest     #V, receives the distances ({@code +inf} where unreachable)
     * @return dest
     */
    static double[] fromVertices(int[] tri, float[] cornerUv, MeshTopology topo, boolean[] source, double[] dest) {
        int nv = source.length, ne = topo.edgeCount();
        double[] len = edgeRestLengths(tri, cornerUv, topo);
        int[] start = new int[nv + 1];
        for (int e = 0; e < ne; e++) {
            start[topo.edges[2 * e] + 1]++;
            start[topo.edges[2 * e + 1] + 1]++;
        }
        for (int v = 0; v < nv; v++) start[v + 1] += start[v];
        int[] adj = new int[2 * ne];
        int[] fill = Arrays.copyOf(start, nv);
        for (int e = 0; e < ne; e++) {
            adj[fill[topo.edges[2 * e]]++] = e;
            adj[fill[topo.edges[2 * e + 1]]++] = e;
        }
        Arrays.fill(dest, Double.POSITIVE_INFINITY);
        PriorityQueue<double[]> q = new PriorityQueue<>((p, r) -> p[0] != r[0] ? Double.compare(p[0], r[0]) : Double.compare(p[1], r[1]));
        for (int v = 0; v < nv; v++) {
            if (source[v]) {
                dest[v] = 0;
                q.add(new double[] {0, v});
            }
        }
        while (!q.isEmpty()) {
            double[] top = q.poll();
            int v = (int) top[1];
            if (top[0] > dest[v]) continue;
            for (int i = start[v]; i < start[v + 1]; i++) {
                int e = adj[i];
                int w = topo.edges[2 * e] == v ? topo.edges[2 * e + 1] : topo.edges[2 * e];
                double nd = top[0] + len[e];
                if (nd < dest[w]) {
                    dest[w] = nd;
                    q.add(new double[] {nd, w});
                }
            }
        }
        return dest;
    }

    /** #E rest length of each edge, taken from the first triangle on it. */
    static double[] edgeRestLengths(int[] tri, float[] cornerUv, MeshTopology topo) {
        double[] len = new double[topo.edgeCount()];
        for (int c = 0; c < tri.length; c++) {
            int f = c / 3, k = c % 3;
            int e = topo.triEdges[c];
            if (topo.edgeTris[2 * e] != f) continue;
            int i = (k + 1) % 3, j = (k + 2) % 3;
            double dx = cornerUv[6 * f + 2 * i] - cornerUv[6 * f + 2 * j], dy = cornerUv[6 * f + 2 * i + 1] - cornerUv[6 * f + 2 * j + 1];
            len[e] = Math.sqrt(dx * dx + dy * dy);
        }
        return len;
    }
}
