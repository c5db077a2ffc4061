package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 12: the tracker against the exact query (speed is measured by kitsuke bench, not here). */
class TrackingFigureTest {
    @Test
    void theTrackedPointsAreTheExactNearestPointsWithFewFallbacks() throws Exception {
        FigureReport r = new TrackingFigure().run(QuickLab.get());
        assertThat(r.number("agreement")).isGreaterThanOrEqualTo(0.995);
        assertThat(r.number("fallbackRate")).isLessThan(0.01);
    }
}
