package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.util.Locale;
import org.junit.jupiter.api.Test;

class CursorReadoutTest {
    private static String scale(PatternCanvas canvas) {
        return String.format(Locale.ROOT, "%.0f px/cm", canvas.view().scale() / 100);
    }

    @Test
    void theScaleShownIsTheNewOneAfterTheWheelZooms() {
        PatternCanvas canvas = new PatternCanvas();
        canvas.setSize(600, 400);
        CursorReadout readout = new CursorReadout(canvas);
        assertThat(readout.text()).isBlank();
        canvas.dispatchEvent(new MouseEvent(canvas, MouseEvent.MOUSE_MOVED, 0, 0, 300, 200, 0, false));
        String before = scale(canvas);
        assertThat(readout.text()).endsWith(before);
        // five steps in: the view's scale doubles, and the readout says so without another mouse move
        canvas.dispatchEvent(new MouseWheelEvent(canvas, MouseEvent.MOUSE_WHEEL, 0, 0, 300, 200, 0, false,
                MouseWheelEvent.WHEEL_UNIT_SCROLL, 1, -5));
        assertThat(scale(canvas)).isNotEqualTo(before);
        assertThat(readout.text()).endsWith(scale(canvas));
        readout.clear();
        assertThat(readout.text()).isBlank();
    }
}
