package dev.kitsuke.mesh;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/** Edges, adjacency, boundary loops and components, on small meshes and on every body. */
class MeshTopologyTest {
    /** A closed octahedron, outward counter-clockwise faces. */
    private static TriMesh octahedron() {
        float[] p = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
        int[] t = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
        return new TriMesh(p, t);
    }

    /** An n x n grid of quads split into triangles, in the plane z = 0, counter-clockwise from +Z. */
    static TriMesh grid(int n) {
        float[] p = new float[(n + 1) * (n + 1) * 3];
        for (int j = 0; j <= n; j++) {
            for (int i = 0; i <= n; i++) {
                p[3 * (j * (n + 1) + i)] = i;
                p[3 * (j * (n + 1) + i) + 1] = j;
            }
        }
        int[] t = new int[n * n * 6];
        int k = 0;
        for (int j = 0; j < n; j++) {
            for (int i = 0; i < n; i++) {
                int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
                t[k++] = a;
                t[k++] = b;
                t[k++] = c;
                t[k++] = a;
                t[k++] = c;
                t[k++] = d;
            }
        }
        return new TriMesh(p, t);
    }

    @Test
    void aClosedMeshHasEulerCharacteristicTwoAndNoBoundary() {
        TriMesh m = octahedron();
        MeshTopology topo = new MeshTopology(m);
        assertThat(m.vertexCount() - topo.edgeCount() + m.triangleCount()).isEqualTo(2);
        assertThat(topo.edgeCount()).isEqualTo(12);
        assertThat(topo.boundaryLoops(m)).isEmpty();
        for (int e = 0; e < topo.edgeCount(); e++) assertThat(topo.isBoundaryEdge(e)).isFalse();
        assertThat(topo.nonManifoldEdges).isZero();
        assertThat(topo.triangleComponents(new int[m.triangleCount()])).isEqualTo(1);
    }

    @Test
    void anOpenGridHasOneBoundaryLoopFollowingTheWinding() {
        TriMesh m = grid(3);
        MeshTopology topo = new MeshTopology(m);
        List<int[]> loops = topo.boundaryLoops(m);
        assertThat(loops).hasSize(1);
        // counter-clockwise around the square, starting at its smallest vertex
        assertThat(loops.get(0)).containsExactly(0, 1, 2, 3, 7, 11, 15, 14, 13, 12, 8, 4);
        assertThat(m.vertexCount() - topo.edgeCount() + m.triangleCount()).isEqualTo(1);
    }

    @Test
    void aHoleIsASecondLoopAndSeparateShellsAreComponents() {
        TriMesh g = grid(3);
        // drop the two triangles of the middle quad: a square hole
        int[] keep = new int[16];
        int k = 0;
        for (int f = 0; f < 18; f++) if (f / 2 != 4) keep[k++] = f;
        TriMesh holed = g.subMesh(keep);
        assertThat(new MeshTopology(holed).boundaryLoops(holed)).hasSize(2);

        TriMesh a = octahedron();
        float[] p = new float[a.pos.length * 2];
        System.arraycopy(a.pos, 0, p, 0, a.pos.length);
        for (int i = 0; i < a.pos.length; i++) p[a.pos.length + i] = a.pos[i] + (i % 3 == 0 ? 5 : 0);
        int[] t = new int[a.tri.length * 2];
        for (int i = 0; i < a.tri.length; i++) {
            t[i] = a.tri[i];
            t[a.tri.length + i] = a.tri[i] + a.vertexCount();
        }
        TriMesh two = new TriMesh(p, t);
        int[] comp = new int[two.triangleCount()];
        assertThat(new MeshTopology(two).triangleComponents(comp)).isEqualTo(2);
        assertThat(comp[0]).isZero();
        assertThat(comp[two.triangleCount() - 1]).isEqualTo(1);
    }

    @Test
    void aNonManifoldEdgeIsCounted() {
        float[] p = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1};
        int[] t = {0, 1, 2, 1, 0, 3, 0, 1, 4};
        assertThat(new MeshTopology(new TriMesh(p, t)).nonManifoldEdges).isEqualTo(1);
    }

    static List<Path> bodies() throws java.io.IOException {
        return ObjReaderTest.bodies();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void adjacencyIsConsistentOnEveryBody(Path file) {
        TriMesh m = ObjReader.read(file).mesh();
        MeshTopology topo = new MeshTopology(m);
        int nf = m.triangleCount();
        for (int f = 0; f < nf; f++) {
            for (int c = 0; c < 3; c++) {
                int e = topo.triEdges[3 * f + c];
                int a = m.tri[3 * f + (c + 1) % 3], b = m.tri[3 * f + (c + 2) % 3];
                // the edge opposite corner c joins the other two corners and lists this triangle
                assertThat(topo.edges[2 * e]).isEqualTo(Math.min(a, b));
                assertThat(topo.edges[2 * e + 1]).isEqualTo(Math.max(a, b));
                assertThat(topo.edgeTris[2 * e] == f || topo.edgeTris[2 * e + 1] == f || topo.nonManifoldEdges > 0).isTrue();
                int g = topo.triNeighbors[3 * f + c];
                if (g >= 0) assertThat(g).isNotEqualTo(f);
            }
        }
        assertThat(topo.vertexTriStart[m.vertexCount()]).isEqualTo(3 * nf);
        for (int v = 0; v < m.vertexCount(); v++) {
            for (int i = topo.vertexTriStart[v]; i < topo.vertexTriStart[v + 1]; i++) {
                int f = topo.vertexTris[i];
                assertThat(m.tri[3 * f] == v || m.tri[3 * f + 1] == v || m.tri[3 * f + 2] == v).isTrue();
            }
        }
        // each closed shell has an even number of half-edges over its edges: 2E = 3F when watertight
        int boundary = 0;
        for (int e = 0; e < topo.edgeCount(); e++) if (topo.isBoundaryEdge(e)) boundary++;
        if (boundary == 0 && topo.nonManifoldEdges == 0) assertThat(2 * topo.edgeCount()).isEqualTo(3 * nf);
        assertThat(topo.triangleComponents(new int[nf])).isGreaterThanOrEqualTo(1);
    }

    @Test
    void theDefaultBodyIsFourClosedShells() {
        TriMesh m = ObjReader.read(Path.of("models/makehuman-default-apose.obj")).mesh();
        MeshTopology topo = new MeshTopology(m);
        assertThat(topo.boundaryLoops(m)).isEmpty();
        assertThat(topo.triangleComponents(new int[m.triangleCount()])).isEqualTo(4);
    }
}
