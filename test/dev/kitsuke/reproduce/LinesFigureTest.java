package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 2: the T-shirt follows its strokes. */
class LinesFigureTest {
    @Test
    void theClothUnderEachPatternStrokeLiesAlongItsBodyStroke() throws Exception {
        FigureReport r = new LinesFigure().run(QuickLab.get());
        assertThat(r.number("strokeDistanceMax")).isLessThan(LinesFigure.FOLLOWS);
        assertThat(r.number("penetratingVertices")).isZero();
        assertThat(r.pictures()).isEmpty();
    }
}
