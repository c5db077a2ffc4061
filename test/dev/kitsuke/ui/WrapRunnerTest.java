package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.wrap.StrokeSet;
import org.junit.jupiter.api.Test;

/** Wrap pairs strokes by rank, so numbers that do not pair up are refused before it starts; what a finished wrap says. */
class WrapRunnerTest {
    @Test
    void bodyStrokeNumbersWithAGapAreRefusedWithTheNumbersOfBothSides() {
        DefaultScene scene = DefaultScene.create();
        StrokeSet set = StrokeSet.ofBody(scene.bodyStrokes());
        assertThat(WrapRunner.unpaired(scene.pattern(), set)).isNull();
        // body stroke 3 deleted and drawn again: it comes back as number 5
        StrokeSet redrawn = set.withRemoved(2).withBodyStroke(scene.bodyStrokes().get(2));
        assertThat(WrapRunner.unpaired(scene.pattern(), redrawn))
                .isEqualTo("Stroke numbers do not pair up: the pattern has 1, 2, 3, 4, the body 1, 2, 4, 5"
                        + " (Renumber strokes, Ctrl+R in either pane, closes the gaps; N sets a stroke's number)");
        // renumbered, they pair up again; a missing stroke is the wrap's own message
        assertThat(WrapRunner.unpaired(scene.pattern(), redrawn.withRenumbered())).isNull();
        assertThat(WrapRunner.unpaired(scene.pattern(), set.withRemoved(2))).isNull();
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
