package dev.kitsuke.mesh;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * The connectivity of a {@link TriMesh}, computed once and then read many times.
 * <ul>
 * <li>{@code edges}: #E*2, vertex pairs with the smaller index first, sorted</li>
 * <li>{@code edgeTris}: #E*2, the one or two triangles on each edge ({@code -1} where there is none;
 *     a non-manifold edge keeps its first two)</li>
 * <li>{@code triEdges}: #F*3, the edge opposite corner k is {@code triEdges[3f+k]}, i.e. edge (k+1, k+2)</li>
 * <li>{@code triNeighbors}: #F*3, the triangle across edge (k+1, k+2), or {@code -1}</li>
 * <li>{@code vertexTriStart}/{@code vertexTris}: CSR lists of the triangles on each vertex</li>
 * </ul>
 */
public final class MeshTopology {
    /** #E*2 vertex pairs (smaller first), sorted. */
    public final int[] edges;
    /** #E*2 triangles on each edge, -1 where none. */
    public final int[] edgeTris;
    /** #F*3 edge opposite each corner. */
    public final int[] triEdges;
    /** #F*3 triangle across the edge opposite each corner, or -1. */
    public final int[] triNeighbors;
    /** #V+1 offsets into {@link #vertexTris}. */
    public final int[] vertexTriStart;
    /** triangles on each vertex, CSR order. */
    public final int[] vertexTris;
    /** number of edges with more than two triangles. */
    public final int nonManifoldEdges;

    private final int vertexCount;

    /**
     * Computes the topology.
     *
     * @param mesh the mesh; only {@code tri} and the vertex count are read
     */
    public MeshTopology(TriMesh mesh) {
        int nf = mesh.triangleCount();
        vertexCount = mesh.vertexCount();
        int[] t = mesh.tri;
        // sort half-edge keys (min, max, face*3+corner) to group equal edges without hashing
        long[] keys = new long[nf * 3];
        for (int f = 0; f < nf; f++) {
            for (int k = 0; k < 3; k++) {
                int a = t[3 * f + (k + 1) % 3], b = t[3 * f + (k + 2) % 3];
                long lo = Math.min(a, b), hi = Math.max(a, b);
                keys[3 * f + k] = (lo * vertexCount + hi) * (3L * nf) + (3L * f + k);
            }
        }
        Arrays.sort(keys);
        long stride = 3L * nf;
        int[] e = new int[keys.length * 2];
        int[] et = new int[keys.length * 2];
        triEdges = new int[nf * 3];
        int ne = 0, nonManifold = 0;
        long prevEdge = -1;
        int count = 0;
        for (long key : keys) {
            long edgeKey = key / stride;
            int corner = (int) (key % stride);
            if (edgeKey != prevEdge) {
                e[2 * ne] = (int) (edgeKey / vertexCount);
                e[2 * ne + 1] = (int) (edgeKey % vertexCount);
                et[2 * ne] = corner / 3;
                et[2 * ne + 1] = -1;
                ne++;
                prevEdge = edgeKey;
                count = 1;
            } else {
                if (count == 1) et[2 * (ne - 1) + 1] = corner / 3;
                if (count == 2) nonManifold++;
                count++;
            }
            triEdges[corner] = ne - 1;
        }
        edges = Arrays.copyOf(e, ne * 2);
        edgeTris = Arrays.copyOf(et, ne * 2);
        nonManifoldEdges = nonManifold;

        triNeighbors = new int[nf * 3];
        for (int c = 0; c < nf * 3; c++) {
            int edge = triEdges[c], f = c / 3;
            int t0 = edgeTris[2 * edge], t1 = edgeTris[2 * edge + 1];
            triNeighbors[c] = t0 == f ? t1 : t0;
        }

        vertexTriStart = new int[vertexCount + 1];
        for (int v : t) vertexTriStart[v + 1]++;
        for (int v = 0; v < vertexCount; v++) vertexTriStart[v + 1] += vertexTriStart[v];
        vertexTris = new int[t.length];
        int[] fill = Arrays.copyOf(vertexTriStart, vertexCount);
        for (int i = 0; i < t.length; i++) vertexTris[fill[t[i]]++] = i / 3;
    }

    /** @return #E */
    public int edgeCount() {
        return edges.length / 2;
    }

    /** @return whether edge {@code e} has a single triangle */
    public boolean isBoundaryEdge(int e) {
        return edgeTris[2 * e + 1] < 0;
    }

    /**
     * Boundary loops, each a list of vertex indices in order, following the triangles' winding.
     * Loops start at their smallest vertex index and are sorted by it (deterministic).
     *
     * @param mesh the mesh this topology was built from
     * @return the loops
     */
    public List<int[]> boundaryLoops(TriMesh mesh) {
        int[] next = new int[vertexCount];
        Arrays.fill(next, -1);
        for (int e = 0; e < edgeCount(); e++) {
            if (!isBoundaryEdge(e)) continue;
            int f = edgeTris[2 * e];
            for (int k = 0; k < 3; k++) {
                if (triEdges[3 * f + k] != e) continue;
                // the boundary runs the way the triangle runs: corner k+1 to corner k+2
                next[mesh.tri[3 * f + (k + 1) % 3]] = mesh.tri[3 * f + (k + 2) % 3];
            }
        }
        List<int[]> loops = new ArrayList<>();
        boolean[] seen = new boolean[vertexCount];
        for (int v = 0; v < vertexCount; v++) {
            if (next[v] < 0 || seen[v]) continue;
            int[] loop = new int[16];
            int n = 0;
            for (int w = v; w >= 0 && !seen[w]; w = next[w]) {
                seen[w] = true;
                if (n == loop.length) loop = Arrays.copyOf(loop, n * 2);
                loop[n++] = w;
            }
            loops.add(Arrays.copyOf(loop, n));
        }
        return loops;
    }

    /**
     * Connected components over shared edges.
     *
     * @param dest #F, receives each triangle's component id; ids count from 0 in order of first triangle
     * @return the number of components
     */
    public int triangleComponents(int[] dest) {
        Arrays.fill(dest, -1);
        int[] stack = new int[dest.length];
        int id = 0;
        for (int seed = 0; seed < dest.length; seed++) {
            if (dest[seed] >= 0) continue;
            int top = 0;
            stack[top++] = seed;
            dest[seed] = id;
            while (top > 0) {
                int f = stack[--top];
                for (int k = 0; k < 3; k++) {
                    int g = triNeighbors[3 * f + k];
                    if (g >= 0 && dest[g] < 0) {
                        dest[g] = id;
                        stack[top++] = g;
                    }
                }
            }
            id++;
        }
        return id;
    }
}
