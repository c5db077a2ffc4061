package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 4 and 15: three garments dressed by strokes on the default body. */
class GalleryFigureTest {
    @Test
    void theTshirtTheSleevelessTopAndTheSkirtWrapOutsideTheBodyWithoutNaN() throws Exception {
        FigureReport r = new GalleryFigure().run(QuickLab.get());
        for (String g : new String[] {"tshirt", "sleeveless", "skirt"}) {
            assertThat(r.number(g + "Triangles")).as(g).isGreaterThan(500);
            assertThat(r.number(g + "NanVertices")).as(g).isZero();
            assertThat(r.number(g + "PenetratingVertices")).as(g).isZero();
            assertThat(r.number(g + "StrainMean")).as(g).isLessThan(0.06);
        }
    }
}
