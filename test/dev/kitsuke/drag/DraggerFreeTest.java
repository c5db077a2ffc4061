package dev.kitsuke.drag;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.GridCloth;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.cloth.Relaxer;
import java.lang.management.ManagementFactory;
import org.junit.jupiter.api.Test;

/** Drags of a flat sheet in free space (no body, no gravity). */
class DraggerFreeTest {
    private final GridCloth sheet = GridCloth.sheet(21, 21, 0.01f, 0, 0, 0);
    private final Relaxer relaxer = new Relaxer(sheet.model(), null, null, RelaxParams.defaults().withGravityStep(0));

    @Test
    void aSurfaceDragWithoutABodyTranslatesTheSheetAndAPinStaysPut() {
        ClothState s = ClothState.of(sheet.model(), sheet.pos());
        s.pinned[0] = true;
        Dragger d = new Dragger(sheet.model(), relaxer);
        d.grab(s, 220, DragMode.SURFACE, PinMode.ATTENUATED);
        for (int k = 0; k < 10; k++) d.moveBy(s, 0, 0, 0.002f);
        assertThat(s.pos[0]).isZero();
        assertThat(s.pos[2]).isZero();
        // far from the pin (no nearer to it than the grab) the sheet moved the full 2 cm, nowhere NaN
        assertThat(s.pos[3 * 440 + 2]).isCloseTo(0.02f, within(1e-3f));
        for (float x : s.pos) assertThat(Float.isFinite(x)).isTrue();
    }

    @Test
    void propagationAllocatesNothing() {
        ClothState s = ClothState.of(sheet.model(), sheet.pos());
        Dragger d = new Dragger(sheet.model(), relaxer, 0);
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        for (DragMode mode : DragMode.values()) {
            d.grab(s, 220, mode, PinMode.ATTENUATED);
            for (int k = 0; k < 2000; k++) d.moveBy(s, 1e-6f, 0, 0);
            long before = mx.getCurrentThreadAllocatedBytes();
            for (int k = 0; k < 1000; k++) d.moveBy(s, 1e-6f, 0, 0);
            long bytes = mx.getCurrentThreadAllocatedBytes() - before;
            assertThat(bytes).as("bytes allocated by 1000 %s moves", mode).isLessThan(1000);
        }
    }
}
