package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 8 and 9: growth from the cloth against growth along the body. */
class GrowthFigureTest {
    @Test
    void growingFromTheClothFoldsFewerEdgesOverAndCrossesTheBodyNoMoreThanGrowingAlongIt() throws Exception {
        FigureReport r = new GrowthFigure().run(QuickLab.get());
        assertThat(r.number("fromClothFoldedEdges")).isLessThan(r.number("alongBodyFoldedEdges"));
        assertThat(r.asPaper()).isTrue();
        // with the knots where the flat sheets meet smoothed out, the flat growth crosses the body no more than growing along it
        assertThat(r.number("fromClothCrossingEdges")).isLessThanOrEqualTo(r.number("alongBodyCrossingEdges"));
    }
}
