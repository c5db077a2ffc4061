package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.wrap.StrokeSet;
import org.junit.jupiter.api.Test;

/** Wrap pairs strokes by rank, so numbers that do not pair up are refused before it starts. */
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
}
