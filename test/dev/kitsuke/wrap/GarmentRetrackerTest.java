package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.pattern.DefaultScene;
import java.util.ArrayList;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** The default T-shirt, wrapped coarsely, moved onto the same body and onto one 10 % taller. */
class GarmentRetrackerTest {
    private static Body body;
    private static WrapResult wrap;

    @BeforeAll
    static void dress() {
        body = BodyLoader.loadDefault(new ArrayList<>());
        DefaultScene scene = DefaultScene.create();
        wrap = Wrapper.wrap(WrapRequest.of(body, BoneSet.fit(body), scene.pattern(), scene.bodyStrokes(), 0.03).withRelaxIterations(20),
                WrapListener.NONE);
    }

    @Test
    void ontoTheSameBodyTheGarmentStaysWhereItWas() {
        ClothState s = GarmentRetracker.retrack(wrap.model(), wrap.state(), body, body, BoneSet.fit(body), 0);
        float[] p = wrap.state().pos;
        SurfacePoint q = new SurfacePoint();
        int outside = 0;
        for (int v = 0; v < wrap.model().vertexCount; v++) {
            int o = 3 * v;
            body.nearest(p[o], p[o + 1], p[o + 2], q);
            float h = (p[o] - q.x) * q.nx + (p[o + 1] - q.y) * q.ny + (p[o + 2] - q.z) * q.nz;
            float moved = (float) Math.sqrt(sq(s.pos[o] - p[o]) + sq(s.pos[o + 1] - p[o + 1]) + sq(s.pos[o + 2] - p[o + 2]));
            if (h >= GarmentRetracker.MIN_CLEARANCE) {
                // outside the body: where it was
                assertThat(moved).isLessThan(1e-5f);
                outside++;
            } else {
                // too close or inside: lifted out to the clearance, along the normal (the normal found again may be
                // another face's where the point lies on an edge)
                assertThat(moved).isCloseTo(GarmentRetracker.MIN_CLEARANCE - h, org.assertj.core.data.Offset.offset(1e-3f));
            }
        }
        assertThat(outside).isGreaterThan(wrap.model().vertexCount * 9 / 10);
        assertThat(s.tracked()).isTrue();
    }

    @Test
    void ontoATallerBodyTheGarmentScalesWithItAndStaysOutside() {
        Body tall = new Body(body.mesh().scaled(1.1f));
        BoneSet bones = BoneSet.fit(tall);
        ClothState s = GarmentRetracker.retrack(wrap.model(), wrap.state(), body, tall, bones, GarmentRetracker.DEFAULT_RELAX_ITERATIONS);
        float[] before = bounds(wrap.state().pos), after = bounds(s.pos);
        // the feet are at y = 0: the garment's box scales by about 1.1 with the body
        assertThat(after[4] / before[4]).isBetween(1.07f, 1.13f);
        assertThat(after[1] / before[1]).isBetween(1.07f, 1.13f);
        assertThat(after[3] - after[0]).isGreaterThan(1.05f * (before[3] - before[0]));
        ClothQuality q = ClothQuality.measure(wrap.model(), s.pos, tall, bones);
        assertThat(q.nanVertices()).isZero();
        assertThat(q.penetratingVertices()).isLessThanOrEqualTo(wrap.quality().penetratingVertices() + 2);
        assertThat(q.edgeStrainMean()).isLessThan(0.15);
        // the old state is left as it was
        assertThat(wrap.state().pos).isNotEqualTo(s.pos);
    }

    private static float sq(float x) {
        return x * x;
    }

    private static float[] bounds(float[] pos) {
        float[] b = {Float.MAX_VALUE, Float.MAX_VALUE, Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE, -Float.MAX_VALUE};
        for (int i = 0; i < pos.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                b[k] = Math.min(b[k], pos[i + k]);
                b[3 + k] = Math.max(b[3 + k], pos[i + k]);
            }
        }
        return b;
    }
}
