package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.wrap.ClothPicker;
import dev.kitsuke.wrap.WrapResult;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The figures draw body strokes on the body, and over a garment on the cloth right over them. */
class StrokeMarksTest {
    private static double offBody(Body body, float[] pts, int i, SurfacePoint sp) {
        body.nearest(pts[i], pts[i + 1], pts[i + 2], sp);
        return Math.sqrt(Math.pow(pts[i] - sp.x, 2) + Math.pow(pts[i + 1] - sp.y, 2) + Math.pow(pts[i + 2] - sp.z, 2));
    }

    @Test
    void withoutAGarmentEverySampleIsOnTheBodyAndTheSamplesAreACentimetreApart() {
        Body body = QuickLab.get().body();
        SurfacePoint sp = new SurfacePoint();
        // the arm strokes' three points stand up to 1.2 cm off the curved top of the arm, and the chords between them more
        for (float[] line : DefaultScene.create().bodyStrokes()) {
            float[] s = StrokeMarks.onBody(body, line);
            for (int i = 0; i < s.length; i += 3) {
                assertThat(offBody(body, s, i, sp)).isLessThan(1e-3);
                if (i > 0) assertThat(Math.hypot(Math.hypot(s[i] - s[i - 3], s[i + 1] - s[i - 2]), s[i + 2] - s[i - 1])).isLessThan(0.011);
            }
        }
    }

    @Test
    void overTheWrappedTShirtEachSampleLiesJustOverTheClothOverItsBodyPoint() {
        Lab lab = QuickLab.get();
        Body body = lab.body();
        WrapResult r = lab.tshirt();
        List<float[]> lines = DefaultScene.create().bodyStrokes();
        SurfacePoint sp = new SurfacePoint();
        ClothPicker.Hit hit = new ClothPicker.Hit();
        for (float[] line : lines) {
            float[] s = StrokeMarks.overCloth(body, line, r.model().tri, r.state().pos);
            int over = 0;
            for (int i = 0; i < s.length; i += 3) {
                double off = offBody(body, s, i, sp);
                // the garment stands 1.5 cm off: a sample is over it, not 3 cm out as the figures drew them before
                assertThat(off).isLessThan(StrokeMarks.CLOTH_REACH + StrokeMarks.OVER_CLOTH);
                float nx = (s[i] - sp.x) / (float) off, ny = (s[i + 1] - sp.y) / (float) off, nz = (s[i + 2] - sp.z) / (float) off;
                if (off > 2e-3 && ClothPicker.pick(r.state().pos, r.model().tri, s[i], s[i + 1], s[i + 2], -nx, -ny, -nz, hit)
                        && Math.abs(hit.t - StrokeMarks.OVER_CLOTH) < 1e-3) over++;
            }
            // the T-shirt covers all of each stroke (the arm strokes run from the shoulder toward the elbow, under the sleeve)
            assertThat(over).as("samples just over the cloth of %d", s.length / 3).isGreaterThan(s.length / 3 * 9 / 10);
        }
    }
}
