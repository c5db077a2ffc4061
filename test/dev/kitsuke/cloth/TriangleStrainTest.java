package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class TriangleStrainTest {
    private static final ClothModel ONE = ClothModel.builder().triangles(new int[] {0, 1, 2})
            .restCorners(new float[] {0, 0, 1, 0, 0, 1}).vertexCount(3).build();

    @Test
    void aTriangleAtRestHasNoStrain() {
        float[] pos = {0, 0, 0, 0, 0, 1, 0, 1, 0};
        assertThat(TriangleStrain.edge(ONE, pos, new float[1])[0]).isCloseTo(0f, within(1e-6f));
        assertThat(TriangleStrain.area(ONE, pos, new float[1])[0]).isCloseTo(0f, within(1e-6f));
    }

    @Test
    void stretchingOneWayShowsInTheLargestEdgeAndInTheArea() {
        float[] pos = {0, 0, 0, 1.1f, 0, 0, 0, 1, 0};
        assertThat(TriangleStrain.edge(ONE, pos, new float[1])[0]).isCloseTo(0.1f, within(1e-5f));
        assertThat(TriangleStrain.area(ONE, pos, new float[1])[0]).isCloseTo(0.1f, within(1e-5f));
        float[] squashed = {0, 0, 0, 0.5f, 0, 0, 0, 0.5f, 0};
        assertThat(TriangleStrain.edge(ONE, squashed, new float[1])[0]).isCloseTo(0.5f, within(1e-5f));
        assertThat(TriangleStrain.area(ONE, squashed, new float[1])[0]).isCloseTo(0.75f, within(1e-5f));
    }

    @Test
    void aCornerThatIsNotANumberShows() {
        float[] pos = {Float.NaN, 0, 0, 1, 0, 0, 0, 1, 0};
        assertThat(TriangleStrain.edge(ONE, pos, new float[1])[0]).isNaN();
    }
}
