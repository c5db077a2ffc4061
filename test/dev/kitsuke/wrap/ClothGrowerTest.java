package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.mesh.MeshTopology;
import dev.kitsuke.mesh.TriMesh;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class ClothGrowerTest {
    /** An n x n grid of squares split into triangles, counter-clockwise in uv, spacing h. */
    private static int[] grid(int n) {
        int[] t = new int[n * n * 6];
        int i = 0;
        for (int y = 0; y < n; y++) {
            for (int x = 0; x < n; x++) {
                int a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
                t[i++] = a; t[i++] = b; t[i++] = d;
                t[i++] = a; t[i++] = d; t[i++] = c;
            }
        }
        return t;
    }

    private static float[] cornerUv(int[] tri, int n, float h) {
        float[] uv = new float[tri.length * 2];
        for (int c = 0; c < tri.length; c++) {
            uv[2 * c] = (tri[c] % (n + 1)) * h;
            uv[2 * c + 1] = (tri[c] / (n + 1)) * h;
        }
        return uv;
    }

    @Test
    void aFlatClothGrownFromOneRotatedTriangleIsARigidCopyOfItsRestShape() {
        int n = 12;
        float h = 0.01f;
        int[] tri = grid(n);
        float[] uv = cornerUv(tri, n, h);
        int nv = (n + 1) * (n + 1);
        MeshTopology topo = new MeshTopology(new TriMesh(new float[nv * 3], tri));
        float[] pos = new float[nv * 3];
        boolean[] pv = new boolean[nv];
        boolean[] pt = new boolean[tri.length / 3];
        // seed: the middle triangle, rotated 90 degrees about x (uv plane -> xz plane) and moved
        int seed = (n / 2 * n + n / 2) * 2;
        pt[seed] = true;
        for (int k = 0; k < 3; k++) {
            int v = tri[3 * seed + k];
            pv[v] = true;
            pos[3 * v] = 1 + (v % (n + 1)) * h;
            pos[3 * v + 1] = 2;
            pos[3 * v + 2] = 3 + (v / (n + 1)) * h;
        }
        List<Integer> rings = new ArrayList<>();
        int placed = ClothGrower.grow(tri, uv, topo, pos, pv, pt, GrowthMode.FROM_CLOTH, 0.02, (p, v, onto) -> { },
                (ptri, pvert, count) -> rings.add(count));
        assertThat(placed).isEqualTo(tri.length / 3);
        assertThat(rings).isSorted().hasSizeGreaterThan(3);
        for (int v = 0; v < nv; v++) {
            assertThat(pv[v]).isTrue();
            assertThat(pos[3 * v]).isCloseTo(1 + (v % (n + 1)) * h, within(1e-5f));
            assertThat(pos[3 * v + 1]).isCloseTo(2f, within(1e-5f));
            assertThat(pos[3 * v + 2]).isCloseTo(3 + (v / (n + 1)) * h, within(1e-5f));
        }
    }

    /** A flat 1 cm grid whose first triangle is placed at its rest position in the xy plane. */
    private record Sheet(int[] tri, float[] uv, MeshTopology topo, float[] pos, boolean[] pv, boolean[] pt) {
        static Sheet seeded(int n) {
            int[] tri = grid(n);
            int nv = (n + 1) * (n + 1);
            Sheet g = new Sheet(tri, cornerUv(tri, n, 0.01f), new MeshTopology(new TriMesh(new float[nv * 3], tri)),
                    new float[nv * 3], new boolean[nv], new boolean[tri.length / 3]);
            g.pt[0] = true;
            for (int k = 0; k < 3; k++) {
                int v = tri[k];
                g.pv[v] = true;
                g.pos[3 * v] = (v % (n + 1)) * 0.01f;
                g.pos[3 * v + 1] = (v / (n + 1)) * 0.01f;
            }
            return g;
        }
    }

    @Test
    void theFrontAdvancesInOrderOfRestDistanceAndCancelStops() {
        int n = 10;
        Sheet g = Sheet.seeded(n);
        int nv = g.pv.length;
        int[] calls = {0};
        int placed = ClothGrower.grow(g.tri, g.uv, g.topo, g.pos, g.pv, g.pt, GrowthMode.FROM_CLOTH, 0.03, (p, v, onto) -> { },
                (ptri, pvert, count) -> {
                    // the far corner of the grid is the last to be reached
                    if (calls[0]++ == 0) assertThat(pvert[nv - 1]).isFalse();
                    return false;
                });
        assertThat(placed).isEqualTo(-1);
        assertThat(calls[0]).isEqualTo(1);
    }

    @Test
    void alongBodyAsksTheProjectorToPutEachNewVertexOnTheSurface() {
        int n = 4;
        Sheet g = Sheet.seeded(n);
        int nv = g.pv.length;
        List<Boolean> onto = new ArrayList<>();
        ClothGrower.grow(g.tri, g.uv, g.topo, g.pos, g.pv, g.pt, GrowthMode.ALONG_BODY, 1, (p, v, o) -> onto.add(o), null);
        assertThat(onto).hasSize(nv - 3).containsOnly(true);
    }
}
