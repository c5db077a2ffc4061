package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 3: strokes on the dressed cloth paired with lower body strokes move the garment down. */
class RewrapFigureTest {
    @Test
    void wrappingAgainWithStrokesOnTheClothMovesTheGarmentToTheNewBodyStrokes() throws Exception {
        FigureReport r = new RewrapFigure().run(QuickLab.get());
        assertThat(r.number("frontMeanShiftY")).isLessThan(-RewrapFigure.DROP / 2);
        assertThat(r.number("backMeanShiftY")).isLessThan(-RewrapFigure.DROP / 2);
        assertThat(r.number("strokeDistanceMax")).isLessThan(LinesFigure.FOLLOWS);
        assertThat(r.number("penetratingVertices")).isZero();
        assertThat(r.asPaper()).isTrue();
    }
}
