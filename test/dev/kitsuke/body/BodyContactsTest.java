package dev.kitsuke.body;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

class BodyContactsTest {
    static Stream<Path> bodies() {
        return TestBodies.files();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void countsPointsInsideAndEdgesCrossingExactly(Path file) {
        Body body = TestBodies.body(file);
        float[] axis = TestBodies.torsoAxis(body);
        int k = axis.length / 3;
        // the axis points (inside), the same pushed 1 m forward (outside)
        float[] pos = new float[6 * k];
        int[] edges = new int[2 * k];
        int[] outer = new int[2 * (k - 1)];
        for (int i = 0; i < k; i++) {
            System.arraycopy(axis, 3 * i, pos, 3 * i, 3);
            pos[3 * (k + i)] = axis[3 * i];
            pos[3 * (k + i) + 1] = axis[3 * i + 1];
            pos[3 * (k + i) + 2] = axis[3 * i + 2] + 1;
            edges[2 * i] = i;
            edges[2 * i + 1] = k + i;
            if (i > 0) {
                outer[2 * (i - 1)] = k + i - 1;
                outer[2 * (i - 1) + 1] = k + i;
            }
        }
        assertThat(BodyContacts.countInside(body, pos, 2 * k)).isEqualTo(k);
        // each axis-to-front edge leaves the body through its front; the edges out in front cross nothing
        assertThat(BodyContacts.countCrossingEdges(body, pos, edges, k)).isEqualTo(k);
        assertThat(BodyContacts.countCrossingEdges(body, pos, outer, k - 1)).isZero();
        // the same check by ray casting
        RayHits hits = new RayHits();
        for (int i = 0; i < k; i++) {
            body.raycast(axis[3 * i], axis[3 * i + 1], axis[3 * i + 2], 0, 0, 1, hits);
            assertThat(hits.count()).isPositive();
            assertThat(hits.entering(0)).isFalse();
        }
    }
}
