package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 6: a sideways drag turns the garment; a pin row on the back holds the cloth near it. */
class PinRowFigureTest {
    @Test
    void aSidewaysDragTurnsTheGarmentAndAPinRowOnTheBackHoldsTheBackAndSlowsTheRightSleeve() throws Exception {
        FigureReport r = new PinRowFigure().run(QuickLab.get());
        assertThat(r.number("freeFrontMeanShiftX")).isGreaterThan(0.02);
        assertThat(r.number("freeBackMeanShiftX")).isLessThan(-0.01);
        assertThat(r.number("pinnedBackDisplacement")).isLessThan(0.6 * r.number("freeBackDisplacement"));
        // measured: the row slows the right sleeve by about a third, it does not hold it still (see the figure)
        assertThat(r.number("pinnedRightSleeveDisplacement")).isLessThan(0.85 * r.number("freeRightSleeveDisplacement"));
    }
}
