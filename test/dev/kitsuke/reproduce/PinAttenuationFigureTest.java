package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 11: naive against attenuated pins. */
class PinAttenuationFigureTest {
    @Test
    void attenuatedPinsDistortTheClothNextToThemLessThanNaivePins() throws Exception {
        FigureReport r = new PinAttenuationFigure().run(QuickLab.get());
        assertThat(r.number("edgesNearPins")).isGreaterThan(10);
        assertThat(r.number("attenuatedStrainMean")).isLessThan(r.number("naiveStrainMean"));
        assertThat(r.number("attenuatedStrainMax")).isLessThan(r.number("naiveStrainMax"));
        assertThat(r.asPaper()).isTrue();
    }
}
