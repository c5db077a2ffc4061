package dev.kitsuke.body;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.SplittableRandom;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/** Invariants of the body queries over every body. */
class BodyTest {
    static Stream<Path> bodies() {
        return TestBodies.files();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void nearestAgreesWithBruteForce(Path file) {
        Body body = TestBodies.body(file);
        float[] b = body.bounds(new float[6]);
        SplittableRandom rnd = new SplittableRandom(7);
        SurfacePoint s = new SurfacePoint();
        SurfacePoint brute = new SurfacePoint();
        float[] p = body.mesh().pos;
        for (int i = 0; i < 200; i++) {
            float x, y, z;
            if (i % 2 == 0) {
                // near the surface: a vertex moved a little
                int v = rnd.nextInt(body.mesh().vertexCount());
                x = p[3 * v] + (float) rnd.nextDouble(-0.02, 0.02);
                y = p[3 * v + 1] + (float) rnd.nextDouble(-0.02, 0.02);
                z = p[3 * v + 2] + (float) rnd.nextDouble(-0.02, 0.02);
            } else {
                x = (float) rnd.nextDouble(b[0] - 0.2, b[3] + 0.2);
                y = (float) rnd.nextDouble(b[1] - 0.2, b[4] + 0.2);
                z = (float) rnd.nextDouble(b[2] - 0.2, b[5] + 0.2);
            }
            body.nearest(x, y, z, s);
            double best = Double.POSITIVE_INFINITY;
            for (int f = 0; f < body.mesh().triangleCount(); f++) {
                best = Math.min(best, body.closestOn(f, x, y, z, brute));
            }
            assertThat((double) s.distance).as("distance at %s %s %s", x, y, z).isCloseTo(Math.sqrt(best), within(1e-6));
            double dx = s.x - x, dy = s.y - y, dz = s.z - z;
            assertThat(Math.sqrt(dx * dx + dy * dy + dz * dz)).isCloseTo(s.distance, within(1e-5));
            assertThat(s.u + s.v + s.w).isCloseTo(1f, within(1e-5f));
            assertThat(Math.min(s.u, Math.min(s.v, s.w))).isGreaterThanOrEqualTo(-1e-6f);
            assertThat(s.nx * s.nx + s.ny * s.ny + s.nz * s.nz).isCloseTo(1f, within(1e-4f));
            // the pseudo-normal's sign agrees with the winding number away from the surface
            if (s.distance > 0.005f) assertThat(s.outside(x, y, z)).isEqualTo(!body.inside(x, y, z));
        }
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void raycastHitsAreSortedOnTheSurfaceAndAlternate(Path file) {
        Body body = TestBodies.body(file);
        float[] axis = TestBodies.torsoAxis(body);
        RayHits hits = new RayHits();
        SurfacePoint s = new SurfacePoint();
        SplittableRandom rnd = new SplittableRandom(3);
        for (int k = 0; k < 9; k++) {
            // from in front of the torso, backwards through it
            float ox = axis[3 * k] + (float) rnd.nextDouble(-0.05, 0.05), oy = axis[3 * k + 1], oz = axis[3 * k + 2] + 1;
            int n = body.raycast(ox, oy, oz, 0, 0, -1, hits);
            assertThat(n).isGreaterThanOrEqualTo(2);
            assertThat(hits.entering(0)).isTrue();
            assertThat(hits.entering(n - 1)).isFalse();
            for (int i = 0; i < n; i++) {
                if (i > 0) assertThat(hits.t(i)).isGreaterThanOrEqualTo(hits.t(i - 1));
                assertThat(hits.z(i)).isCloseTo(oz - hits.t(i), within(1e-5f));
                body.nearest(hits.x(i), hits.y(i), hits.z(i), s);
                assertThat(s.distance).isLessThan(1e-5f);
            }
            // between the first and last hit the ray is inside the body
            float mid = 0.5f * (hits.t(0) + hits.t(n - 1));
            if (n == 2) assertThat(body.inside(ox, oy, oz - mid)).isTrue();
        }
        assertThat(body.raycast(0, 10, 0, 0, 1, 0, hits)).isZero();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void insideAlongTheAxisAndOutsideFarAway(Path file) {
        Body body = TestBodies.body(file);
        float[] axis = TestBodies.torsoAxis(body);
        for (int k = 0; k < axis.length; k += 3) {
            assertThat(body.inside(axis[k], axis[k + 1], axis[k + 2])).as("axis point %d", k / 3).isTrue();
            assertThat(body.windingNumber(axis[k], axis[k + 1], axis[k + 2])).isCloseTo(1, within(0.1));
        }
        float[] b = body.bounds(new float[6]);
        for (float[] q : new float[][] {{0, b[4] + 0.3f, 0}, {b[3] + 0.5f, 1, 0}, {0, 1, b[5] + 1}, {0, 1, b[2] - 1}, {0, b[1] - 0.5f, 0}}) {
            assertThat(body.inside(q[0], q[1], q[2])).isFalse();
            assertThat(body.windingNumber(q[0], q[1], q[2])).isCloseTo(0, within(0.05));
        }
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void insideToleratesSmallHoles(Path file) {
        Body body = TestBodies.body(file);
        float[] axis = TestBodies.torsoAxis(body);
        // punch a hole of about 5 cm through the chest: the two rings of triangles around the vertex
        // in front of the axis
        RayHits hits = new RayHits();
        body.raycast(axis[12], axis[13], axis[14] + 1, 0, 0, -1, hits);
        int seed = body.mesh().tri[3 * hits.tri(0)];
        MeshTopologyRings rings = new MeshTopologyRings(body);
        boolean[] drop = rings.twoRing(seed);
        int kept = 0;
        for (boolean d : drop) if (!d) kept++;
        int[] keep = new int[kept];
        for (int f = 0, k = 0; f < drop.length; f++) if (!drop[f]) keep[k++] = f;
        Body holed = new Body(body.mesh().subMesh(keep));
        assertThat(holed.topology().boundaryLoops(holed.mesh())).isNotEmpty();
        for (int k = 0; k < axis.length; k += 3) {
            assertThat(holed.inside(axis[k], axis[k + 1], axis[k + 2])).isTrue();
            assertThat(holed.windingNumber(axis[k], axis[k + 1], axis[k + 2])).isGreaterThan(0.8);
        }
        float[] b = body.bounds(new float[6]);
        assertThat(holed.inside(0, 1, b[5] + 0.5f)).isFalse();
        assertThat(holed.inside(b[3] + 0.3f, 1, 0)).isFalse();
    }

    /** The triangles within two rings of a vertex. */
    private record MeshTopologyRings(Body body) {
        boolean[] twoRing(int v) {
            int[] start = body.topology().vertexTriStart, tris = body.topology().vertexTris, tri = body.mesh().tri;
            boolean[] in = new boolean[body.mesh().triangleCount()];
            for (int k = start[v]; k < start[v + 1]; k++) {
                int f = tris[k];
                for (int c = 0; c < 3; c++) {
                    int w = tri[3 * f + c];
                    for (int j = start[w]; j < start[w + 1]; j++) in[tris[j]] = true;
                }
            }
            return in;
        }
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void normalsAreUnitAndFaceOutward(Path file) {
        Body body = TestBodies.body(file);
        float[] vn = body.vertexNormals();
        float[] p = body.mesh().pos;
        int outward = 0, tested = 0, n = body.mesh().vertexCount();
        int[] shell = new int[n];
        for (int f = 0; f < body.mesh().triangleCount(); f++) {
            for (int k = 0; k < 3; k++) shell[body.mesh().tri[3 * f + k]] = body.shellOf(f);
        }
        for (int v = 0; v < n; v++) {
            float len = vn[3 * v] * vn[3 * v] + vn[3 * v + 1] * vn[3 * v + 1] + vn[3 * v + 2] * vn[3 * v + 2];
            assertThat(len).isCloseTo(1f, within(1e-4f));
            if (v % 10 == 0 && shell[v] == body.shellOf(0)) {
                tested++;
                float x = p[3 * v] + 0.001f * vn[3 * v], y = p[3 * v + 1] + 0.001f * vn[3 * v + 1], z = p[3 * v + 2] + 0.001f * vn[3 * v + 2];
                if (!body.inside(x, y, z)) outward++;
            }
        }
        // a step of 1 mm along the normal leaves the outer shell almost everywhere (not in lips, eyelids, between fingers)
        assertThat(outward).isGreaterThan((int) (0.95 * tested));
    }
}
