package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import org.junit.jupiter.api.Test;

/** Wrap pairs strokes by rank, so numbers that do not pair up are refused before it starts, by the numbers shown; what a finished wrap says. */
class WrapRunnerTest {
    @Test
    void strokesThatDoNotPairUpAreRefusedByTheNumbersTheViewsShow() {
        DefaultScene scene = DefaultScene.create();
        StrokeSet set = StrokeSet.ofBody(scene.bodyStrokes());
        assertThat(WrapRunner.unpaired(scene.pattern(), set, false)).isNull();
        // body stroke 3 deleted and drawn again gets its number back, and pairs as before
        StrokeSet redrawn = set.withRemoved(2).withBodyStroke(scene.bodyStrokes().get(2));
        assertThat(redrawn.sorted(Surface.BODY).stream().map(s -> s.order()).toList()).containsExactly(1, 2, 3, 4);
        assertThat(WrapRunner.unpaired(scene.pattern(), redrawn, false)).isNull();
        // body stroke 3 numbered 5 instead: the labels would pair it with pattern stroke 3, the wrap too, by rank
        java.util.List<SurfaceStroke> k = new java.util.ArrayList<>(set.withRemoved(2).strokes());
        k.add(SurfaceStroke.onBody(scene.bodyStrokes().get(2), 5));
        StrokeSet five = StrokeSet.of(k);
        assertThat(WrapRunner.unpaired(scene.pattern(), five, false))
                .isEqualTo("Stroke numbers do not pair up: 4 strokes on the pattern (1, 2, 3, 4), 4 on the body (1, 2, 4, 5): "
                        + "body stroke 5 has no partner on the pattern, pattern stroke 3 has none on the body"
                        + " (select a stroke, in either pane, and press N to give it its partner's number)");
        assertThat(WrapRunner.unpaired(scene.pattern(), five.withRenumbered(), false)).isNull();
        // a missing stroke, by the numbers shown (not by rank: 3 is the one missing, not 4)
        assertThat(WrapRunner.unpaired(scene.pattern(), set.withRemoved(2), false))
                .isEqualTo("4 strokes on the pattern (1, 2, 3, 4), 3 on the body (1, 2, 4): pattern stroke 3 has none on the body"
                        + " (delete the strokes not to pair, or draw their partners)");
        assertThat(WrapRunner.unpaired(scene.pattern(), StrokeSet.EMPTY, false))
                .isEqualTo("No strokes on the body: draw body strokes 1, 2, 3, 4 (Draw, K), the partners of the pattern's");
    }

    @Test
    void onAWrapAgainTheOtherSideIsTheCloth() {
        DefaultScene scene = DefaultScene.create();
        Pattern oneCloth = scene.pattern().withStrokes(java.util.List.of()).withStrokeAdded(0, new float[] {0, 0, 0, 0.1f});
        StrokeSet set = StrokeSet.ofBody(scene.bodyStrokes()).withRemoved(1).withRemoved(1).withRemoved(1);
        assertThat(WrapRunner.unpaired(oneCloth, set, true)).isNull();
        StrokeSet two = StrokeSet.ofBody(scene.bodyStrokes()).withRemoved(1).withRemoved(2);
        assertThat(WrapRunner.unpaired(oneCloth, two, true)).isEqualTo("1 stroke on the cloth (1), 2 on the body (1, 3): "
                + "body stroke 3 has no partner on the cloth (delete the strokes not to pair, or draw their partners)");
    }

    @Test
    void aWrapThatMissesTheQualityBarsSaysWhichFirst() {
        // the figures of a bad wrap: 130 crossing edges, 530 flipped, strain 901 %
        ClothQuality bad = new ClothQuality(7600, 14670, 22000, 0, 530, 9.01, 0.1255, 3, 0.2, 0, 130, 0);
        assertThat(WrapRunner.wrapped("Wrapped", 3260, bad, ""))
                .isEqualTo("Wrapped in 3.3 s \u2014 quality bars not met: 130 edges through the body, 530 flipped, strain max 901 %");
        ClothQuality stretched = new ClothQuality(7600, 14670, 22000, 0, 0, 0.15, 0.01, 0.3, 0.02, 2, 0, 0);
        assertThat(WrapRunner.wrapped("Wrapped again", 1000, stretched, ""))
                .isEqualTo("Wrapped again in 1.0 s \u2014 quality bars not met: 2 vertices inside the body, strain max 15 %");
        ClothQuality loose = new ClothQuality(7600, 14670, 22000, 0, 0, 0.09, 0.025, 0.3, 0.02, 0, 0, 0);
        assertThat(WrapRunner.wrapped("Wrapped", 3260, loose, "")).isEqualTo("Wrapped in 3.3 s \u2014 quality bars not met: strain mean 2.5 %");
        ClothQuality good = new ClothQuality(7600, 14670, 22000, 0, 0, 0.089, 0.0195, 0.3, 0.02, 0, 0, 0);
        assertThat(good.meetsBars()).isTrue();
        assertThat(WrapRunner.wrapped("Wrapped", 3260, good, " (+120 triangles from refining)"))
                .isEqualTo("Wrapped in 3.3 s: 14,670 cloth triangles (+120 triangles from refining), within the quality bars");
        // with the bars missed, whether refining did anything is still said
        assertThat(WrapRunner.wrapped("Wrapped", 3260, loose, " (+120 triangles from refining)"))
                .isEqualTo("Wrapped in 3.3 s (+120 triangles from refining) \u2014 quality bars not met: strain mean 2.5 %");
        assertThat(WrapRunner.wrapped("Wrapped", 3260, loose, ", none refined (no edge can cut into the body)"))
                .isEqualTo("Wrapped in 3.3 s, none refined (no edge can cut into the body) \u2014 quality bars not met: strain mean 2.5 %");
    }
}
