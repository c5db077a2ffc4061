package dev.kitsuke.body;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.bench.TorsoCloud;
import dev.kitsuke.bench.TrackerBenchmark;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/** The Skin-style tracker: its points lie on the surface and match the exact nearest point. */
class SurfaceTrackerTest {
    private static final int N = 2000;

    static Stream<Path> bodies() {
        return TestBodies.files();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void trackedPointsLieOnTheSurfaceAndMatchTheExactQuery(Path file) {
        Body body = TestBodies.body(file);
        TorsoCloud cloud = TorsoCloud.around(body, N, 20, 5);
        SurfaceTracker tracker = new SurfaceTracker(body);
        int[] tri = new int[N];
        float[] closest = new float[3 * N];
        float[] normal = new float[3 * N];
        tracker.init(cloud.at(0), N, tri, closest, normal);
        SurfacePoint s = new SurfacePoint();
        long agree = 0;
        for (int step = 1; step <= 30; step++) {
            float[] pos = cloud.at(step);
            int fallbacks = tracker.update(pos, N, tri, closest, normal);
            assertThat(fallbacks).isBetween(0, N / 10);
            for (int i = 0; i < N; i++) {
                // on the surface: on its own triangle, to float precision
                float[] tp = body.triPos;
                double d2 = Triangles.closest(tp, 9 * tri[i], closest[3 * i], closest[3 * i + 1], closest[3 * i + 2], s);
                assertThat(Math.sqrt(d2)).isLessThan(1e-6);
                float nl = normal[3 * i] * normal[3 * i] + normal[3 * i + 1] * normal[3 * i + 1] + normal[3 * i + 2] * normal[3 * i + 2];
                assertThat(nl).isBetween(0.999f, 1.001f);
                body.nearest(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], s);
                double dx = s.x - closest[3 * i], dy = s.y - closest[3 * i + 1], dz = s.z - closest[3 * i + 2];
                if (dx * dx + dy * dy + dz * dz <= 1e-12) agree++;
                // never farther than the exact nearest point by more than float rounding
                double tx = pos[3 * i] - closest[3 * i], ty = pos[3 * i + 1] - closest[3 * i + 1], tz = pos[3 * i + 2] - closest[3 * i + 2];
                assertThat(Math.sqrt(tx * tx + ty * ty + tz * tz)).isGreaterThanOrEqualTo(s.distance - 1e-6);
            }
        }
        assertThat(agree / (30.0 * N)).isGreaterThanOrEqualTo(0.995);
    }

    @Test
    void agreesWithTheExactQueryOverTheBenchmarkMotion() {
        double[] figures = TrackerBenchmark.agreement(TestBodies.defaultBody(), 60);
        System.out.printf(java.util.Locale.ROOT, "trackerAgreement %.5f (within %.0e m of the exact nearest point), fallbacks %.4f per point and step%n",
                figures[0], TrackerBenchmark.AGREE, figures[1]);
        assertThat(figures[0]).as("fraction within 1e-6 m of the exact nearest point").isGreaterThanOrEqualTo(0.995);
        assertThat(figures[1]).as("BVH fallbacks per point and step").isLessThan(0.05);
    }

    @Test
    void theSameInputsGiveBitIdenticalTracks() {
        Body a = TestBodies.defaultBody();
        Body b = new Body(a.mesh());
        int[][] tris = new int[2][];
        float[][] points = new float[2][];
        int k = 0;
        for (Body body : new Body[] {a, b}) {
            TorsoCloud cloud = TorsoCloud.around(body, 500, 10, 9);
            SurfaceTracker tracker = new SurfaceTracker(body);
            int[] tri = new int[500];
            float[] closest = new float[1500];
            float[] normal = new float[1500];
            tracker.init(cloud.at(0), 500, tri, closest, normal);
            for (int step = 1; step < 25; step++) tracker.update(cloud.at(step), 500, tri, closest, normal);
            tris[k] = tri;
            points[k++] = closest;
        }
        assertThat(tris[1]).isEqualTo(tris[0]);
        assertThat(points[1]).isEqualTo(points[0]);
        assertThat(b.trackerTables().table).isEqualTo(a.trackerTables().table);
    }

    @Test
    void jumpsFallBackToTheExactQuery() {
        Body body = TestBodies.defaultBody();
        SurfaceTracker tracker = new SurfaceTracker(body);
        float[] pos = {0.3f, 1.2f, 0.2f, -0.3f, 0.5f, 0.1f, 0, 1.7f, 0};
        int[] tri = {-1, -1, -1};
        float[] closest = new float[9];
        float[] normal = new float[9];
        tracker.init(pos, 3, tri, closest, normal);
        // teleport: each point to where another one was
        float[] moved = {pos[3], pos[4], pos[5], pos[6], pos[7], pos[8], pos[0], pos[1], pos[2]};
        int fallbacks = tracker.update(moved, 3, tri, closest, normal);
        assertThat(fallbacks).isEqualTo(3);
        SurfacePoint s = new SurfacePoint();
        for (int i = 0; i < 3; i++) {
            body.nearest(moved[3 * i], moved[3 * i + 1], moved[3 * i + 2], s);
            assertThat(closest[3 * i]).isEqualTo(s.x);
            assertThat(closest[3 * i + 1]).isEqualTo(s.y);
            assertThat(closest[3 * i + 2]).isEqualTo(s.z);
            assertThat(tri[i]).isEqualTo(s.tri);
        }
        // one point, untracked (-1): the exact answer
        tri[1] = -1;
        tracker.updateOne(moved, 1, tri, closest, normal);
        body.nearest(moved[3], moved[4], moved[5], s);
        assertThat(tri[1]).isEqualTo(s.tri);
    }
}
