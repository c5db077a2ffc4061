package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyContacts;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.SurfaceTracker;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/** Adaptive √3 refinement: the paper's edge test, manifold output without T-junctions, kept Euler characteristic and rest area. */
class Sqrt3RefinerTest {
    private static final Sqrt3Refiner.Limits LIMITS = new Sqrt3Refiner.Limits(4, 0);

    @Test
    void edgeTestFollowsTheFormula() {
        // body point P 1 cm below A; edges of 1 cm
        // tangent to the body: (d+L) sin 90 = 2 cm > L, no cut
        assertThat(Sqrt3Refiner.mayCut(0, 0, 0, 0.01f, 0, 0, 0, -0.01f, 0)).isFalse();
        // straight at P: sin 0 = 0 < L but (d+L) cos 0 = 2 cm > L, no cut (the edge stops at P)
        assertThat(Sqrt3Refiner.mayCut(0, 0, 0, 0, -0.01f, 0, 0, -0.01f, 0)).isFalse();
        // 60 degrees from A->P with d = 0.2 L: (1.2 L) sin 60 = 1.04 L, no; at 45 degrees with d = 0.2 L: 0.85 L both, cut
        float l = 0.01f, d = 0.002f;
        assertThat(Sqrt3Refiner.mayCut(0, 0, 0, l * (float) Math.sin(Math.toRadians(60)), -l * (float) Math.cos(Math.toRadians(60)), 0, 0, -d, 0)).isFalse();
        assertThat(Sqrt3Refiner.mayCut(0, 0, 0, l * (float) Math.sin(Math.toRadians(45)), -l * (float) Math.cos(Math.toRadians(45)), 0, 0, -d, 0)).isTrue();
        // pointing away from the body never cuts
        assertThat(Sqrt3Refiner.mayCut(0, 0, 0, 0, l, 0, 0, -d, 0)).isFalse();
    }

    @Test
    void uniformRefinementOfAFlatTorusKeepsItClosedManifoldAndFlips() {
        ClothModel m = torus(12, 8);
        ClothState s = ClothState.of(m, torusPositions(12, 8));
        assertThat(euler(m)).isZero();
        double area = m.totalRestArea();
        for (int round = 0; round < 2; round++) {
            boolean[] all = new boolean[m.triangleCount()];
            Arrays.fill(all, true);
            Sqrt3Refiner.Refined r = Sqrt3Refiner.refine(m, s, all, null, 0, LIMITS);
            assertThat(r.split()).isEqualTo(m.triangleCount());
            assertThat(r.model().triangleCount()).isEqualTo(3 * m.triangleCount());
            m = r.model();
            s = r.state();
            assertClosedManifold(m);
            assertThat(euler(m)).isZero();
            assertThat(m.totalRestArea()).isCloseTo(area, within(1e-9 * area + 1e-9));
        }
        // away from the two seam loops every old edge was flipped: no triangle keeps a pending edge there
        int pending = 0;
        for (int f = 0; f < m.triangleCount(); f++) if (m.pendingCorner[f] >= 0) pending++;
        assertThat(pending).isLessThan(m.triangleCount() / 5);
        assertThat(s.vertexCount()).isEqualTo(m.vertexCount);
    }

    @Test
    void adaptiveRefinementOfASheetHasNoTJunctionsAndKeepsTheBoundary() {
        GridCloth g = GridCloth.sheet(10, 10, 0.01f, 0, 0, 0);
        ClothModel m = g.model();
        ClothState s = ClothState.of(m, g.pos());
        s.pinned[0] = true;
        double area = m.totalRestArea();
        int chi = euler(m);
        double boundaryLength = boundaryRestLength(m);
        Random rnd = new Random(3);
        for (int round = 0; round < 5; round++) {
            boolean[] some = new boolean[m.triangleCount()];
            for (int f = 0; f < some.length; f++) some[f] = rnd.nextInt(4) == 0;
            Sqrt3Refiner.Refined r = Sqrt3Refiner.refine(m, s, some, null, 0, LIMITS);
            m = r.model();
            s = r.state();
            assertThat(m.topology.nonManifoldEdges).isZero();
            assertThat(euler(m)).isEqualTo(chi);
            assertThat(m.totalRestArea()).isCloseTo(area, within(1e-9));
            // a T-junction would leave an inner boundary: the boundary keeps its length and its one loop
            assertThat(boundaryRestLength(m)).isCloseTo(boundaryLength, within(1e-6));
            assertThat(m.topology.boundaryLoops(new dev.kitsuke.mesh.TriMesh(s.pos, m.tri))).hasSize(1);
            assertNeighbourGenerationsDifferByAtMostOne(m);
            // new vertices lie in the sheet's plane, in its rest position (the sheet was laid out at rest)
            for (int v = 0; v < m.vertexCount; v++) assertThat(s.pos[3 * v + 2]).isCloseTo(0f, within(1e-7f));
            assertThat(ClothQuality.measure(m, s.pos, null, null).edgeStrainMax()).isLessThan(1e-4);
        }
        assertThat(s.pinned[0]).isTrue();
        assertThat(m.triangleCount()).isGreaterThan(2 * 81 * 2);
    }

    @Test
    void limitsStopTheRefinement() {
        GridCloth g = GridCloth.sheet(4, 4, 0.01f, 0, 0, 0);
        ClothModel m = g.model();
        ClothState s = ClothState.of(m, g.pos());
        boolean[] all = new boolean[m.triangleCount()];
        Arrays.fill(all, true);
        assertThat(Sqrt3Refiner.refine(m, s, all, null, 0, new Sqrt3Refiner.Limits(0, 0)).split()).isZero();
        assertThat(Sqrt3Refiner.refine(m, s, all, null, 0, new Sqrt3Refiner.Limits(5, 0.02f)).split()).isZero();
        int levels = 0;
        for (int round = 0; round < 6; round++) {
            all = new boolean[m.triangleCount()];
            Arrays.fill(all, true);
            Sqrt3Refiner.Refined r = Sqrt3Refiner.refine(m, s, all, null, 0, new Sqrt3Refiner.Limits(2, 0));
            m = r.model();
            s = r.state();
        }
        for (int f = 0; f < m.triangleCount(); f++) levels = Math.max(levels, m.level[f]);
        assertThat(levels).isEqualTo(2);
    }

    static Stream<Path> bodies() {
        return ClothTestBodies.files();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void coarseTubeOnTheBodyRefinesWhereItsEdgesDipAndStaysOutside(Path file) {
        Body body = ClothTestBodies.body(file);
        GridCloth g = ClothTestBodies.torsoTube(body, 24, 5);
        ClothState s = ClothState.of(g.model(), g.pos());
        Relaxer relaxer = new Relaxer(g.model(), body, BoneSet.none(), RelaxParams.defaults().withGravityStep(0));
        relaxer.relax(s, 50);
        boolean[] flags = new boolean[g.model().triangleCount()];
        int flagged = Sqrt3Refiner.flag(g.model(), s, flags);
        SurfaceTracker tracker = new SurfaceTracker(body);
        Sqrt3Refiner.Refined r = Sqrt3Refiner.refine(g.model(), s, tracker, 0.0025f, Sqrt3Refiner.Limits.defaults(), 3);
        assertThat(flagged).isGreaterThan(0);
        assertThat(r.split()).isGreaterThanOrEqualTo(flagged);
        ClothModel m = r.model();
        assertThat(euler(m)).isZero();
        assertThat(m.topology.nonManifoldEdges).isZero();
        assertThat(m.totalRestArea()).isCloseTo(g.model().totalRestArea(), within(1e-6));
        // new vertices are tracked and pushed out of the body
        assertThat(r.state().tracked()).isTrue();
        for (int v = g.model().vertexCount; v < m.vertexCount; v++) assertThat(r.state().bodyTri[v]).isNotNegative();
        new Relaxer(m, body, BoneSet.none(), RelaxParams.defaults().withGravityStep(0)).relax(r.state(), 30);
        assertThat(BodyContacts.countInside(body, r.state().pos, m.vertexCount)).isZero();
    }

    private static void assertClosedManifold(ClothModel m) {
        assertThat(m.topology.nonManifoldEdges).isZero();
        for (int e = 0; e < m.edgeCount(); e++) assertThat(m.topology.isBoundaryEdge(e)).as("edge %d", e).isFalse();
    }

    private static void assertNeighbourGenerationsDifferByAtMostOne(ClothModel m) {
        for (int f = 0; f < m.triangleCount(); f++) {
            for (int k = 0; k < 3; k++) {
                int g = m.topology.triNeighbors[3 * f + k];
                if (g >= 0) assertThat(Math.abs(m.level[f] - m.level[g])).isLessThanOrEqualTo(1);
            }
        }
    }

    private static int euler(ClothModel m) {
        int used = 0;
        boolean[] seen = new boolean[m.vertexCount];
        for (int v : m.tri) if (!seen[v]) {
            seen[v] = true;
            used++;
        }
        return used - m.edgeCount() + m.triangleCount();
    }

    private static double boundaryRestLength(ClothModel m) {
        double sum = 0;
        for (int e = 0; e < m.edgeCount(); e++) if (m.topology.isBoundaryEdge(e)) sum += m.restLength[e];
        return sum;
    }

    /** A flat torus: an nu x nv grid of 1 cm cells wrapped both ways (two seam loops). */
    static ClothModel torus(int nu, int nv) {
        float h = 0.01f;
        int[] tri = new int[nu * nv * 6];
        float[] uv = new float[tri.length * 2];
        int f = 0;
        for (int j = 0; j < nv; j++) {
            for (int i = 0; i < nu; i++) {
                int a = j * nu + i, b = j * nu + (i + 1) % nu, c = ((j + 1) % nv) * nu + (i + 1) % nu, d = ((j + 1) % nv) * nu + i;
                float u0 = i * h, u1 = (i + 1) * h, v0 = j * h, v1 = (j + 1) * h;
                int[] t1 = {a, b, c}, t2 = {a, c, d};
                float[] r1 = {u0, v0, u1, v0, u1, v1}, r2 = {u0, v0, u1, v1, u0, v1};
                System.arraycopy(t1, 0, tri, 3 * f, 3);
                System.arraycopy(r1, 0, uv, 6 * f, 6);
                f++;
                System.arraycopy(t2, 0, tri, 3 * f, 3);
                System.arraycopy(r2, 0, uv, 6 * f, 6);
                f++;
            }
        }
        return ClothModel.builder().triangles(tri).restCorners(uv).vertexCount(nu * nv).build();
    }

    private static float[] torusPositions(int nu, int nv) {
        float[] p = new float[nu * nv * 3];
        for (int j = 0; j < nv; j++) {
            for (int i = 0; i < nu; i++) {
                double a = 2 * Math.PI * i / nu, b = 2 * Math.PI * j / nv;
                int v = 3 * (j * nu + i);
                p[v] = (float) ((0.2 + 0.05 * Math.cos(b)) * Math.cos(a));
                p[v + 1] = (float) (0.05 * Math.sin(b));
                p[v + 2] = (float) ((0.2 + 0.05 * Math.cos(b)) * Math.sin(a));
            }
        }
        return p;
    }
}
