package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 13: bones against edges through the thin parts. */
class BonesFigureTest {
    @Test
    void withBonesNoEdgePassesThroughTheForearmOrNeckAndWithoutSomeDo() throws Exception {
        FigureReport r = new BonesFigure().run(QuickLab.get());
        assertThat(r.number("forearmSheetWithBonesEdgesThrough") + r.number("neckSheetWithBonesEdgesThrough")).isZero();
        assertThat(r.number("forearmSheetWithoutBonesEdgesThrough") + r.number("neckSheetWithoutBonesEdgesThrough")).isPositive();
        // on the T-shirt itself the vertex collision already keeps the edges out (measured: 0 either way)
        assertThat(r.number("withBonesEdgesThroughArmsAndNeck")).isLessThanOrEqualTo(r.number("withoutBonesEdgesThroughArmsAndNeck"));
        assertThat(r.asPaper()).isTrue();
    }
}
