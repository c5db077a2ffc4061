package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 8 and 9: growth from the cloth against growth along the body. */
class GrowthFigureTest {
    @Test
    void growingFromTheClothFoldsFewerEdgesOverButCrossesTheBodyMoreThanGrowingAlongIt() throws Exception {
        FigureReport r = new GrowthFigure().run(QuickLab.get());
        assertThat(r.number("fromClothFoldedEdges")).isLessThan(r.number("alongBodyFoldedEdges"));
        assertThat(r.asPaper()).isTrue();
        // measured, not the paper's way (and what README says of the flat growth): more edges through the body
        assertThat(r.number("fromClothCrossingEdges")).isGreaterThan(r.number("alongBodyCrossingEdges"));
    }
}
