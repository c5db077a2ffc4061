package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Strokes come along onto a body opened in place of theirs, as the garment does. */
class GarmentMoveTest {
    @Test
    void bodyStrokesGoToTheSamePlaceOnATallerCopyAndKeepTheirNumbers() {
        Body body = BodyLoader.loadDefault(new ArrayList<>());
        Body tall = new Body(body.mesh().scaled(1.1f));
        // numbers with a gap (3 deleted), and a cloth stroke
        List<float[]> drawn = DefaultScene.create().bodyStrokes().stream().map(p -> onSurface(body, p)).toList();
        List<SurfaceStroke> strokes = new ArrayList<>(List.of(SurfaceStroke.onBody(drawn.get(0), 1), SurfaceStroke.onBody(drawn.get(1), 2),
                SurfaceStroke.onBody(drawn.get(3), 4), SurfaceStroke.onCloth(new float[] {0, 1, 0, 0, 1.1f, 0}, new int[] {0, 1}, new float[4], 1)));
        StrokeSet set = StrokeSet.of(strokes);

        StrokeSet moved = GarmentMove.strokesOnto(set, body, tall, false);
        assertThat(moved.sorted(Surface.BODY).stream().map(SurfaceStroke::order)).containsExactly(1, 2, 4);
        // without the garment its cloth stroke goes
        assertThat(moved.count(Surface.CLOTH)).isZero();
        for (SurfaceStroke k : moved.sorted(Surface.BODY)) {
            float[] before = strokes.stream().filter(s -> s.order() == k.order() && s.surface() == Surface.BODY).findFirst().orElseThrow().points();
            float[] after = k.points();
            assertThat(after).hasSameSizeAs(before);
            // scaled about the feet and the middle, as the body was scaled about the origin: the point 1.1 times as far out
            for (int i = 0; i < before.length; i++) assertThat((double) after[i]).isCloseTo(1.1 * before[i], within(1e-4));
            for (int i = 0; i < after.length; i += 3) {
                assertThat(tall.nearest(after[i], after[i + 1], after[i + 2], new SurfacePoint()).distance).isLessThan(1e-5f);
            }
        }
        // with the garment, its cloth stroke stays: it names the garment's triangles
        assertThat(GarmentMove.strokesOnto(set, body, tall, true).count(Surface.CLOTH)).isEqualTo(1);
    }

    private static float[] onSurface(Body body, float[] p) {
        float[] q = p.clone();
        SurfacePoint s = new SurfacePoint();
        for (int i = 0; i < q.length; i += 3) {
            body.nearest(p[i], p[i + 1], p[i + 2], s);
            q[i] = s.x;
            q[i + 1] = s.y;
            q[i + 2] = s.z;
        }
        return q;
    }

    @Test
    void theStatusLineSaysWhatCameAlongAndTheFirstWarning() {
        Path f = Path.of("tall.obj");
        assertThat(GarmentMove.opened(f, true, 4, List.of())).isEqualTo("Opened tall.obj; the garment and the 4 body strokes moved onto it");
        assertThat(GarmentMove.opened(f, false, 1, List.of())).isEqualTo("Opened tall.obj; the body stroke moved onto it");
        assertThat(GarmentMove.opened(f, false, 0, List.of("tall.obj: 1 shell faced inward", "x"))).isEqualTo("Opened tall.obj (tall.obj: 1 shell faced inward, +1 more)");
    }
}
