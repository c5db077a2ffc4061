package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 14: adaptive sqrt(3) refinement against edges sunk into the body. */
class RefinementFigureTest {
    @Test
    void refiningTheFlaggedPartsLeavesFewerEdgesThroughTheBody() throws Exception {
        FigureReport r = new RefinementFigure().run(QuickLab.get());
        assertThat(r.number("flaggedTriangles")).isPositive();
        assertThat(r.number("splitTriangles")).isGreaterThanOrEqualTo(r.number("flaggedTriangles"));
        assertThat(r.number("onCrossingEdges")).isLessThan(r.number("offCrossingEdges"));
        assertThat(r.number("onPenetratingVertices")).isZero();
        assertThat(r.number("wrapOnTriangles")).isGreaterThan(r.number("wrapOffTriangles"));
        assertThat(r.number("wrapOnCrossingEdges")).isLessThanOrEqualTo(r.number("wrapOffCrossingEdges"));
        assertThat(r.number("wrapOnPenetratingVertices")).isZero();
    }
}
