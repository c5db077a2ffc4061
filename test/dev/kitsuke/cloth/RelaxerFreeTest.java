package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.lang.management.ManagementFactory;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

/** The relaxer in free space (no body): gravity, shape matching, bending, pins, determinism, allocation. */
class RelaxerFreeTest {
    private static final RelaxParams NO_GRAVITY = RelaxParams.defaults().withGravityStep(0);

    @Test
    void restShapeOnlyFallsRigidly() {
        GridCloth g = GridCloth.sheet(20, 15, 0.01f, -0.1f, 1.2f, 0.3f);
        ClothState s = ClothState.of(g.model(), g.pos());
        RelaxParams p = RelaxParams.defaults();
        new Relaxer(g.model(), null, null, p).relax(s, 100);
        float expected = 100 * p.gravityStep();
        for (int v = 0; v < g.model().vertexCount; v++) {
            assertThat(s.pos[3 * v] - g.pos()[3 * v]).isCloseTo(0f, within(2e-6f));
            assertThat(g.pos()[3 * v + 1] - s.pos[3 * v + 1]).isCloseTo(expected, within(2e-5f));
            assertThat(s.pos[3 * v + 2] - g.pos()[3 * v + 2]).isCloseTo(0f, within(2e-6f));
        }
        assertThat(ClothQuality.measure(g.model(), s.pos, null, null).edgeStrainMax()).isLessThan(1e-4);
    }

    @Test
    void pinnedVerticesNeverMove() {
        GridCloth g = GridCloth.sheet(15, 15, 0.01f, 0, 1, 0);
        float[] start = stretched(g.pos(), 1.2f, 0.9f);
        ClothState s = ClothState.of(g.model(), start);
        for (int i = 0; i < 15; i++) s.pinned[14 * 15 + i] = true;
        s.pinned[0] = true;
        new Relaxer(g.model(), null, null, RelaxParams.defaults().withGravityStep(0.001f)).relax(s, 200);
        int moved = 0;
        for (int v = 0; v < g.model().vertexCount; v++) {
            boolean same = s.pos[3 * v] == start[3 * v] && s.pos[3 * v + 1] == start[3 * v + 1] && s.pos[3 * v + 2] == start[3 * v + 2];
            if (s.pinned[v]) assertThat(same).as("pinned vertex %d", v).isTrue();
            else if (!same) moved++;
        }
        assertThat(moved).isEqualTo(g.model().vertexCount - 16);
    }

    @Test
    void strainNeverRisesWithoutABody() {
        GridCloth g = GridCloth.sheet(25, 20, 0.01f, 0, 0, 0);
        ClothState s = ClothState.of(g.model(), stretched(g.pos(), 1.25f, 1.1f));
        Relaxer r = new Relaxer(g.model(), null, null, NO_GRAVITY);
        ClothQuality q = ClothQuality.measure(g.model(), s.pos, null, null);
        double startMean = q.edgeStrainMean();
        for (int i = 0; i < 1500; i++) {
            r.iterate(s);
            ClothQuality next = ClothQuality.measure(g.model(), s.pos, null, null);
            // slack: float rounding of 1 cm edges at metre coordinates is about 1e-5 strain
            assertThat(next.edgeStrainMean()).as("mean strain at iteration %d", i).isLessThanOrEqualTo(q.edgeStrainMean() + 2e-5);
            assertThat(next.edgeStrainMax()).as("max strain at iteration %d", i).isLessThanOrEqualTo(q.edgeStrainMax() + 2e-5);
            q = next;
        }
        assertThat(startMean).isGreaterThan(0.1);
        // a uniform stretch relaxes from the free boundary inward, so it takes many local iterations
        assertThat(q.edgeStrainMax()).isLessThan(0.02);
    }

    @Test
    void randomDisturbanceRelaxesToTheRestShape() {
        GridCloth g = GridCloth.sheet(20, 20, 0.01f, 0, 0, 0);
        float[] start = g.pos().clone();
        java.util.Random rnd = new java.util.Random(7);
        for (int i = 0; i < start.length; i++) start[i] += (float) (rnd.nextGaussian() * 0.002);
        ClothState s = ClothState.of(g.model(), start);
        assertThat(ClothQuality.measure(g.model(), s.pos, null, null).edgeStrainMean()).isGreaterThan(0.1);
        new Relaxer(g.model(), null, null, NO_GRAVITY).relax(s, 300);
        ClothQuality q = ClothQuality.measure(g.model(), s.pos, null, null);
        assertThat(q.edgeStrainMax()).isLessThan(0.02);
        assertThat(q.areaStrainMax()).isLessThan(0.03);
        assertThat(q.nanVertices()).isZero();
    }

    @Test
    void bendingSpreadsASharpCrease() {
        // a sheet folded 90 degrees along its middle column of vertices
        GridCloth g = GridCloth.sheet(21, 10, 0.01f, 0, 0, 0);
        float[] start = g.pos().clone();
        for (int v = 0; v < g.model().vertexCount; v++) {
            float x = start[3 * v];
            if (x > 0.1f) {
                start[3 * v] = 0.1f;
                start[3 * v + 2] = x - 0.1f;
            }
        }
        assertThat(maxFoldDegrees(g.model(), start)).isCloseTo(90, within(1e-3));
        ClothState stiff = ClothState.of(g.model(), start), soft = ClothState.of(g.model(), start);
        new Relaxer(g.model(), null, null, NO_GRAVITY.withBending(0.2f)).relax(stiff, 500);
        new Relaxer(g.model(), null, null, NO_GRAVITY.withBending(0)).relax(soft, 500);
        assertThat(maxFoldDegrees(g.model(), stiff.pos)).isLessThan(30);
        // without bending the triangles are already at rest: nothing moves the crease
        assertThat(maxFoldDegrees(g.model(), soft.pos)).isCloseTo(90, within(0.01));
        assertThat(ClothQuality.measure(g.model(), stiff.pos, null, null).edgeStrainMax()).isLessThan(0.05);
    }

    /** Largest angle between the normals of the two triangles of an interior edge (0 when flat). */
    static double maxFoldDegrees(ClothModel m, float[] p) {
        double worst = 0;
        for (int b = 0; b < m.bendPairCount(); b++) {
            int a = m.bendPairs[4 * b], h = m.bendPairs[4 * b + 1], c = m.bendPairs[4 * b + 2], d = m.bendPairs[4 * b + 3];
            double[] n1 = unitNormal(p, a, h, c), n2 = unitNormal(p, h, a, d);
            double cos = n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2];
            worst = Math.max(worst, Math.toDegrees(Math.acos(Math.max(-1, Math.min(1, cos)))));
        }
        return worst;
    }

    private static double[] unitNormal(float[] p, int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
        double x = uy * vz - uz * vy, y = uz * vx - ux * vz, z = ux * vy - uy * vx, l = Math.sqrt(x * x + y * y + z * z);
        return new double[] {x / l, y / l, z / l};
    }

    @Test
    void twoRunsAreBitIdentical() {
        float[] a = run(), b = run();
        assertThat(Arrays.equals(a, b)).isTrue();
    }

    private static float[] run() {
        GridCloth g = GridCloth.tube(40, 12, 0.1f, 0.12f, 0.2f, 0, 1, 0);
        ClothState s = ClothState.of(g.model(), stretched(g.pos(), 1.1f, 0.95f));
        new Relaxer(g.model(), null, null, RelaxParams.defaults()).relax(s, 50);
        return s.pos;
    }

    @Test
    void anIterationAllocatesNothing() {
        GridCloth g = GridCloth.tube(60, 30, 0.1f, 0.11f, 0.3f, 0, 1, 0);
        ClothState s = ClothState.of(g.model(), g.pos());
        Relaxer r = new Relaxer(g.model(), null, null, RelaxParams.defaults());
        // warm up so the JIT has compiled the kernels (compilation itself happens on other threads)
        r.relax(s, 3000);
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long id = Thread.currentThread().getId();
        long before = mx.getThreadAllocatedBytes(id);
        r.relax(s, 500);
        long after = mx.getThreadAllocatedBytes(id);
        // the two reads themselves may cost a few dozen bytes; 500 iterations of any per-iteration
        // allocation would cost far more than this slack
        assertThat(after - before).isLessThan(1024);
    }

    /** The sheet scaled by sx, sy about its first vertex. */
    static float[] stretched(float[] pos, float sx, float sy) {
        float[] p = pos.clone();
        for (int i = 0; i < p.length; i += 3) {
            p[i] = pos[0] + (pos[i] - pos[0]) * sx;
            p[i + 1] = pos[1] + (pos[i + 1] - pos[1]) * sy;
        }
        return p;
    }

    /** Largest distance of a vertex from the plane through vertices (0,0), (nu-1,0), (0,nv-1). */
    private static double flatness(float[] p, int nu, int nv) {
        int a = 0, b = nu - 1, c = (nv - 1) * nu;
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        double l = Math.sqrt(nx * nx + ny * ny + nz * nz);
        double worst = 0;
        for (int v = 0; v < nu * nv; v++) {
            double d = ((p[3 * v] - p[3 * a]) * nx + (p[3 * v + 1] - p[3 * a + 1]) * ny + (p[3 * v + 2] - p[3 * a + 2]) * nz) / l;
            worst = Math.max(worst, Math.abs(d));
        }
        return worst;
    }
}
