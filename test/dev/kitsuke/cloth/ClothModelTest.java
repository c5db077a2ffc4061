package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class ClothModelTest {
    @Test
    void tubeWeldsItsSeamWithTwoRestPointsPerSeamVertex() {
        int around = 12, rows = 5;
        ClothModel m = GridCloth.tube(around, rows, 0.1f, 0.1f, 0.2f, 0, 0, 0).model();
        assertThat(m.vertexCount).isEqualTo(around * rows);
        assertThat(m.triangleCount()).isEqualTo(2 * around * (rows - 1));
        int seams = 0;
        for (boolean s : m.seamEdge) if (s) seams++;
        // the column of vertical edges at the weld
        assertThat(seams).isEqualTo(rows - 1);
        // a closed tube: Euler characteristic V - E + F = 0, and every non-boundary edge bends
        assertThat(m.vertexCount - m.edgeCount() + m.triangleCount()).isZero();
        assertThat(m.bendPairCount()).isEqualTo(m.edgeCount() - 2 * around);
        double w = 2 * Math.PI * 0.1;
        assertThat(m.totalRestArea()).isCloseTo(w * 0.2, within(1e-6));
        double lumped = 0;
        for (float a : m.vertexArea) lumped += a;
        assertThat(lumped).isCloseTo(m.totalRestArea(), within(1e-6));
        // seam edges keep their rest length although the two sides' rest points are a rest width apart
        for (int e = 0; e < m.edgeCount(); e++) {
            if (m.seamEdge[e]) assertThat(m.restLength[e]).isCloseTo(0.05f, within(1e-6f));
        }
    }

    @Test
    void bendPairsHaveTheirOppositeVerticesOnBothSides() {
        ClothModel m = GridCloth.sheet(4, 3, 0.01f, 0, 0, 0).model();
        for (int b = 0; b < m.bendPairCount(); b++) {
            int a = m.bendPairs[4 * b], h = m.bendPairs[4 * b + 1], c = m.bendPairs[4 * b + 2], d = m.bendPairs[4 * b + 3];
            assertThat(new int[] {a, h, c, d}).doesNotHaveDuplicates();
        }
        assertThat(m.bendPairCount()).isEqualTo(m.edgeCount() - 2 * (3 + 2));
    }

    @Test
    void inverseRestMatrixInvertsTheRestEdges() {
        ClothModel m = GridCloth.sheet(3, 3, 0.02f, 0, 0, 0).model();
        for (int f = 0; f < m.triangleCount(); f++) {
            float a = m.restUv[6 * f + 2] - m.restUv[6 * f], b = m.restUv[6 * f + 4] - m.restUv[6 * f];
            float c = m.restUv[6 * f + 3] - m.restUv[6 * f + 1], d = m.restUv[6 * f + 5] - m.restUv[6 * f + 1];
            float[] inv = {m.restInv[4 * f], m.restInv[4 * f + 1], m.restInv[4 * f + 2], m.restInv[4 * f + 3]};
            assertThat(a * inv[0] + b * inv[2]).isCloseTo(1f, within(1e-5f));
            assertThat(a * inv[1] + b * inv[3]).isCloseTo(0f, within(1e-5f));
            assertThat(c * inv[0] + d * inv[2]).isCloseTo(0f, within(1e-5f));
            assertThat(c * inv[1] + d * inv[3]).isCloseTo(1f, within(1e-5f));
        }
    }

    @Test
    void rejectsClockwiseAndMalformedInput() {
        assertThatThrownBy(() -> ClothModel.builder().triangles(new int[] {0, 1, 2}).restCorners(new float[] {0, 0, 0, 1, 1, 0}).build())
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("clockwise");
        assertThatThrownBy(() -> ClothModel.builder().triangles(new int[] {0, 1, 2}).restCorners(new float[] {0, 0, 1, 0}).build())
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("cornerUv length");
        assertThatThrownBy(() -> ClothModel.builder().triangles(new int[] {0, 1, 1}).restCorners(new float[] {0, 0, 1, 0, 0, 1}).build())
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("repeats");
        assertThatThrownBy(() -> ClothModel.builder().triangles(new int[] {0, 1, 2}).restCorners(new float[] {0, 0, 1, 0, 0, Float.NaN}).build())
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("finite");
    }

    @Test
    void stateCopiesAreIndependent() {
        GridCloth g = GridCloth.sheet(3, 3, 0.01f, 0, 0, 0);
        ClothState s = ClothState.of(g.model(), g.pos());
        s.pinned[4] = true;
        ClothState c = s.copy();
        s.pos[0] = 7;
        s.pinned[4] = false;
        assertThat(c.pos[0]).isZero();
        assertThat(c.pinned[4]).isTrue();
        c.copyFrom(s);
        assertThat(c.pos[0]).isEqualTo(7f);
        assertThat(c.pinned[4]).isFalse();
    }
}
