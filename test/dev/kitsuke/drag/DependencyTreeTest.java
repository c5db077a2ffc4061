package dev.kitsuke.drag;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.cloth.EdgeGraph;
import dev.kitsuke.cloth.GridCloth;
import org.junit.jupiter.api.Test;

class DependencyTreeTest {
    private static final int N = 11;
    private static final float S = 0.01f;
    private final GridCloth sheet = GridCloth.sheet(N, N, S, 0, 0, 0);
    private final PathSearch search = new PathSearch(EdgeGraph.of(sheet.model()));

    private static int at(int i, int j) {
        return j * N + i;
    }

    @Test
    void theTreeReachesEveryVertexParentsFirstWithShortestPathParents() {
        boolean[] pinned = new boolean[N * N];
        DependencyTree t = DependencyTree.build(search, sheet.pos(), pinned, at(5, 5), PinMode.ATTENUATED);
        assertThat(t.count).isEqualTo(N * N);
        assertThat(t.order[0]).isEqualTo(at(5, 5));
        assertThat(t.parent[at(5, 5)]).isEqualTo(-1);
        boolean[] seen = new boolean[N * N];
        for (int i = 0; i < t.count; i++) {
            int v = t.order[i];
            if (i > 0) assertThat(seen[t.parent[v]]).as("parent of %d settled before it", v).isTrue();
            seen[v] = true;
            // no pins: the whole cloth moves fully
            assertThat(t.attenuation[v]).isEqualTo(1f);
        }
        // a parent is a grid neighbour one step nearer the root
        int v = at(9, 5);
        assertThat(t.parent[v]).isEqualTo(at(8, 5));
    }

    @Test
    void attenuationFadesToZeroAtThePinsAndIsFullNoNearerThanTheGrab() {
        boolean[] pinned = new boolean[N * N];
        pinned[at(0, 5)] = true;
        DependencyTree t = DependencyTree.build(search, sheet.pos(), pinned, at(4, 5), PinMode.ATTENUATED);
        assertThat(t.rootPinDistance).isCloseTo(4 * S, within(1e-6f));
        assertThat(t.attenuation[at(0, 5)]).isZero();
        assertThat(t.attenuation[at(2, 5)]).isCloseTo(0.5f, within(1e-5f));
        assertThat(t.attenuation[at(1, 5)]).isCloseTo(0.25f, within(1e-5f));
        assertThat(t.attenuation[at(8, 5)]).isEqualTo(1f);
        DependencyTree naive = DependencyTree.build(search, sheet.pos(), pinned, at(4, 5), PinMode.NAIVE);
        assertThat(naive.attenuation[at(1, 5)]).isEqualTo(1f);
        assertThat(naive.attenuation[at(0, 5)]).isZero();
    }

    @Test
    void aRowOfPinsCutsOffTheFarSideButNaivePinsDoNot() {
        boolean[] pinned = new boolean[N * N];
        for (int j = 0; j < N; j++) pinned[at(6, j)] = true;
        DependencyTree t = DependencyTree.build(search, sheet.pos(), pinned, at(2, 5), PinMode.ATTENUATED);
        // columns 0..5; the pins themselves are not passed through
        assertThat(t.count).isEqualTo(6 * N);
        for (int j = 0; j < N; j++) {
            for (int i = 7; i < N; i++) {
                assertThat(t.parent[at(i, j)]).isEqualTo(-1);
                assertThat(t.attenuation[at(i, j)]).isZero();
            }
        }
        DependencyTree naive = DependencyTree.build(search, sheet.pos(), pinned, at(2, 5), PinMode.NAIVE);
        assertThat(naive.count).isEqualTo(N * N);
        assertThat(naive.attenuation[at(9, 5)]).isEqualTo(1f);
    }

    @Test
    void aRowOfPinsWithGapsHoldsWhatIsBehindItAsFirmlyAsTheGaps() {
        // every other vertex of column 6 pinned: paths reach the far side through the gaps
        boolean[] pinned = new boolean[N * N];
        for (int j = 0; j < N; j += 2) pinned[at(6, j)] = true;
        DependencyTree t = DependencyTree.build(search, sheet.pos(), pinned, at(2, 5), PinMode.ATTENUATED);
        assertThat(t.count).isEqualTo(N * N - (N + 1) / 2);
        float gaps = 0;
        for (int j = 1; j < N; j += 2) gaps = Math.max(gaps, t.attenuation[at(6, j)]);
        // in a gap the drag is about a quarter of the grabbed point's (one spacing from a pin, the grab about four)
        assertThat(gaps).isBetween(0.15f, 0.35f);
        for (int j = 0; j < N; j++) {
            for (int i = 7; i < N; i++) {
                assertThat(t.attenuation[at(i, j)]).as("(%d, %d)", i, j).isPositive().isLessThanOrEqualTo(gaps);
            }
        }
        // on the grabbed side, away from the row, it is the grabbed point's
        assertThat(t.attenuation[at(0, 5)]).isEqualTo(1f);
    }

    @Test
    void aPinnedGrabMovesNothing() {
        boolean[] pinned = new boolean[N * N];
        pinned[at(3, 3)] = true;
        DependencyTree t = DependencyTree.build(search, sheet.pos(), pinned, at(3, 3), PinMode.ATTENUATED);
        assertThat(t.count).isZero();
    }

    @Test
    void propagationAroundATubeTurnsTheVectorToStayTangent() {
        // a ring of vertices on a circle; normals point outward
        int n = 24;
        float[] pos = new float[3 * n], normal = new float[3 * n];
        int[] edges = new int[2 * n];
        for (int k = 0; k < n; k++) {
            double a = 2 * Math.PI * k / n;
            normal[3 * k] = (float) Math.sin(a);
            normal[3 * k + 2] = (float) Math.cos(a);
            pos[3 * k] = 0.1f * normal[3 * k];
            pos[3 * k + 2] = 0.1f * normal[3 * k + 2];
            edges[2 * k] = Math.min(k, (k + 1) % n);
            edges[2 * k + 1] = Math.max(k, (k + 1) % n);
        }
        PathSearch ring = new PathSearch(new EdgeGraph(n, edges));
        DependencyTree t = DependencyTree.build(ring, pos, new boolean[n], 0, PinMode.ATTENUATED);
        float[] vec = new float[3 * n];
        // at vertex 0 (normal +Z) the drag goes along +X, around the ring
        DragPropagator.propagate(t, normal, 0.01f, 0, 0, new float[3 * n], new float[2 * n], vec);
        for (int k = 0; k < n; k++) {
            float d = vec[3 * k] * normal[3 * k] + vec[3 * k + 1] * normal[3 * k + 1] + vec[3 * k + 2] * normal[3 * k + 2];
            assertThat(d).as("vector at %d is tangent", k).isCloseTo(0f, within(1e-5f));
            float len = (float) Math.sqrt(vec[3 * k] * vec[3 * k] + vec[3 * k + 1] * vec[3 * k + 1] + vec[3 * k + 2] * vec[3 * k + 2]);
            assertThat(len).isCloseTo(0.01f, within(1e-6f));
        }
        // a quarter round (normal +X), the vector points along -Z: the same way around
        assertThat(vec[3 * 6 + 2]).isCloseTo(-0.01f, within(1e-5f));
        // half way round, both branches meet going the way each came from
        assertThat(vec[3 * 12]).isCloseTo(-0.01f, within(1e-5f));
    }

    @Test
    void aDownwardDragOverACapStaysDownwardOnTheFarSide() {
        // a ring in the y-z plane, as over a shoulder from the front (normal +Z) to the back (-Z)
        int n = 24;
        float[] pos = new float[3 * n], normal = new float[3 * n];
        int[] edges = new int[2 * n];
        for (int k = 0; k < n; k++) {
            double a = 2 * Math.PI * k / n;
            normal[3 * k + 1] = (float) Math.sin(a);
            normal[3 * k + 2] = (float) Math.cos(a);
            pos[3 * k + 1] = 0.1f * normal[3 * k + 1];
            pos[3 * k + 2] = 0.1f * normal[3 * k + 2];
            edges[2 * k] = Math.min(k, (k + 1) % n);
            edges[2 * k + 1] = Math.max(k, (k + 1) % n);
        }
        PathSearch ring = new PathSearch(new EdgeGraph(n, edges));
        DependencyTree t = DependencyTree.build(ring, pos, new boolean[n], 0, PinMode.ATTENUATED);
        float[] vec = new float[3 * n];
        DragPropagator.propagate(t, normal, 0, -0.01f, 0, new float[3 * n], new float[2 * n], vec);
        for (int k = 0; k < n; k++) {
            float d = vec[3 * k] * normal[3 * k] + vec[3 * k + 1] * normal[3 * k + 1] + vec[3 * k + 2] * normal[3 * k + 2];
            assertThat(d).as("vector at %d is tangent", k).isCloseTo(0f, within(1e-5f));
            assertThat(vec[3 * k + 1]).as("vector at %d does not point up", k).isLessThanOrEqualTo(1e-6f);
        }
        // the back (normal -Z) goes down in full, as the front does; the top (normal +Y) stays
        assertThat(vec[3 * 12 + 1]).isCloseTo(-0.01f, within(1e-5f));
        assertThat(vec[3 * 6 + 1]).isCloseTo(0f, within(1e-5f));
        assertThat(vec[3 * 6 + 2]).isCloseTo(0f, within(1e-5f));
    }
}
