package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 10: propagation turned by the body normals against the cloth normals. */
class PropagationFigureTest {
    @Test
    void theClothNormalsTurnTheDragOffTheBodyMoreThanTheBodyNormalsDo() throws Exception {
        FigureReport r = new PropagationFigure().run(QuickLab.get());
        assertThat(r.number("alongClothOffSurfaceFraction")).isGreaterThan(2 * r.number("alongBodyOffSurfaceFraction"));
        assertThat(r.number("alongBodyPenetratingVertices")).isZero();
        assertThat(r.asPaper()).isTrue();
    }
}
