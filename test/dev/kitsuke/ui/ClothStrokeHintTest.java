package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.wrap.StrokeSet;
import java.util.List;
import org.junit.jupiter.api.Test;

/** After a cloth stroke is drawn, the status bar says what Wrap again still needs. */
class ClothStrokeHintTest {
    private static final float[] LINE = {0, 1.1f, 0.1f, 0, 1.2f, 0.1f};

    @Test
    void theHintFollowsWhatTheBodyHas() {
        List<float[]> four = DefaultScene.create().bodyStrokes();
        StrokeSet cloth = StrokeSet.EMPTY.withClothStroke(LINE, new int[] {0, 0}, new float[4]);
        assertThat(StrokeEditing.clothHint(cloth, 1)).isEqualTo("draw body stroke 1 to pair with it, then press Wrap again");
        StrokeSet one = cloth.withBodyStroke(four.get(0));
        assertThat(StrokeEditing.clothHint(one, 1)).isEqualTo("it pairs with body stroke 1; press Wrap again");
        // the wrap's own body strokes are still there: as many body strokes as cloth strokes are wanted
        StrokeSet old = StrokeSet.ofBody(four).withClothStroke(LINE, new int[] {0, 0}, new float[4]);
        assertThat(StrokeEditing.clothHint(old, 1)).isEqualTo("it pairs with body stroke 1, but Wrap again wants as many body strokes"
                + " as cloth strokes (4 and 1): delete the body strokes not to pair, or Clear (Shift+Delete) and draw both again");
    }
}
