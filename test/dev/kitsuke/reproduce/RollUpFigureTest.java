package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 7: rolling the hem up under a row of pins. */
class RollUpFigureTest {
    @Test
    void pinsAcrossTheChestHoldItWhileTheHemRisesWhereWithoutPinsTheWholeGarmentSlidesUp() throws Exception {
        FigureReport r = new RollUpFigure().run(QuickLab.get());
        assertThat(r.number("freeChestRise")).isGreaterThan(0.5 * RollUpFigure.LIFT);
        assertThat(r.number("pinnedHemRise")).isGreaterThan(0.5 * RollUpFigure.LIFT);
        assertThat(r.number("pinnedChestRise")).isLessThan(0.5 * r.number("freeChestRise"));
        assertThat(r.asPaper()).isTrue();
    }
}
