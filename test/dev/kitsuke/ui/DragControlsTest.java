package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.cloth.ClothQuality;
import org.junit.jupiter.api.Test;

/** The line after a drag warns when the drag stretched the cloth past the bar or cut it into the body. */
class DragControlsTest {
    private static ClothQuality quality(double strainMax, int crossing) {
        return new ClothQuality(100, 180, 280, 0, 0, strainMax, 0.01, strainMax, 0.01, 0, crossing, 0);
    }

    @Test
    void aDragThatStretchesOrCutsTheClothSaysSoAndHowToUndoIt() {
        assertThat(DragControls.draggedLine("along the body", quality(0.06, 0), quality(0.09, 0))).isEqualTo("Dragged (along the body)");
        // already past the bar before: only a clear worsening is worth a warning
        assertThat(DragControls.draggedLine("along the body", quality(0.27, 0), quality(0.29, 0))).isEqualTo("Dragged (along the body)");
        assertThat(DragControls.draggedLine("along the body", quality(0.27, 0), quality(0.85, 0)))
                .isEqualTo("The drag stretched the cloth (strain up to 85 %); Ctrl+Z undoes it");
        assertThat(DragControls.draggedLine("vertex", quality(0.06, 0), quality(0.06, 3)))
                .isEqualTo("The drag cut 3 more edges into the body; Ctrl+Z undoes it");
        assertThat(DragControls.draggedLine("rigid", quality(0.06, 0), quality(0.5, 1)))
                .isEqualTo("The drag stretched the cloth (strain up to 50 %) and cut 1 more edge into the body; Ctrl+Z undoes it");
    }
}
