package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class StrokeRaysTest {
    /** The cube [-1, 1]^3, outward triangles. */
    static Body cube() {
        float[] p = new float[24];
        for (int i = 0; i < 8; i++) {
            p[3 * i] = (i & 1) == 0 ? -1 : 1;
            p[3 * i + 1] = (i & 2) == 0 ? -1 : 1;
            p[3 * i + 2] = (i & 4) == 0 ? -1 : 1;
        }
        int[] t = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
        return new Body(new TriMesh(p, t));
    }

    @Test
    void laserRaysGiveTheFrontAndTheBackStrokes() {
        StrokeRays rays = new StrokeRays(cube(), 0.01f);
        for (int i = 0; i <= 10; i++) {
            float x = -0.5f + 0.1f * i;
            assertThat(rays.addBodyRay(x, 0.2f, 5, 0, 0, -1)).isEqualTo(2);
        }
        float[] front = rays.front(), back = rays.back();
        assertThat(front).hasSize(33);
        assertThat(back).hasSize(33);
        for (int i = 0; i < 11; i++) {
            assertThat(front[3 * i]).isCloseTo(-0.5f + 0.1f * i, within(1e-5f));
            assertThat(front[3 * i + 2]).isCloseTo(1f, within(1e-5f));
            assertThat(back[3 * i + 2]).isCloseTo(-1f, within(1e-5f));
            assertThat(back[3 * i]).isCloseTo(front[3 * i], within(1e-6f));
        }
    }

    @Test
    void missesAndPointsCloserThanTheSpacingAddNothing() {
        StrokeRays rays = new StrokeRays(cube(), 0.05f);
        assertThat(rays.addBodyRay(3, 0, 5, 0, 0, -1)).isZero();
        rays.addBodyRay(0, 0, 5, 0, 0, -1);
        rays.addBodyRay(0.01f, 0, 5, 0, 0, -1);
        rays.addBodyRay(0.1f, 0, 5, 0, 0, -1);
        assertThat(rays.front()).hasSize(6);
        assertThat(rays.back()).hasSize(6);
        // a miss before the first hit is where the drag began; one after it, where the drag left the surface
        assertThat(rays.missed()).isZero();
        assertThat(rays.addBodyRay(3, 0, 5, 0, 0, -1)).isZero();
        rays.addBodyRay(0.5f, 0, 5, 0, 0, -1);
        assertThat(rays.missed()).isEqualTo(1);
        assertThat(rays.front()).hasSize(9);
    }

    @Test
    void aLaserDragAcrossTheDefaultChestMakesTwoNumberedStrokesOnItsFrontAndBack() {
        Body body = BodyLoader.loadDefault(new ArrayList<>());
        StrokeRays rays = new StrokeRays(body, 0.004f);
        // a vertical drag down the middle of the torso, seen from the front
        for (float y = 1.30f; y >= 1.00f; y -= 0.01f) rays.addBodyRay(0.05f, y, 3, 0, 0, -1);
        float[] front = rays.front(), back = rays.back();
        assertThat(front.length / 3).isGreaterThan(20);
        assertThat(back.length / 3).isGreaterThan(20);
        for (int i = 2; i < front.length; i += 3) assertThat(front[i]).isGreaterThan(0.03f);
        for (int i = 2; i < back.length; i += 3) assertThat(back[i]).isLessThan(-0.02f);
        StrokeSet s = StrokeSet.ofBody(List.of(front)).withBodyStroke(front).withBodyStroke(back);
        assertThat(s.strokes().stream().map(SurfaceStroke::order).toList()).containsExactly(1, 2, 3);
        assertThat(s.count(Surface.BODY)).isEqualTo(3);
    }

    @Test
    void aClothRayRecordsItsTriangleAndBarycentrics() {
        float[] pos = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
        int[] tri = {0, 1, 2, 1, 3, 2};
        StrokeRays rays = new StrokeRays(cube(), 0f);
        assertThat(rays.addClothRay(pos, tri, 0.2f, 0.3f, 1, 0, 0, -1)).isTrue();
        assertThat(rays.addClothRay(pos, tri, 0.9f, 0.8f, -1, 0, 0, 1)).isTrue();
        assertThat(rays.addClothRay(pos, tri, 2, 2, 1, 0, 0, -1)).isFalse();
        assertThat(rays.clothTri()).containsExactly(0, 1);
        float[] bary = rays.clothBary();
        assertThat(bary[0]).isCloseTo(0.2f, within(1e-6f));
        assertThat(bary[1]).isCloseTo(0.3f, within(1e-6f));
        SurfaceStroke s = SurfaceStroke.onCloth(rays.front(), rays.clothTri(), bary, 1);
        float[] again = s.positions(pos, tri, new float[6]);
        assertThat(again[3]).isCloseTo(0.9f, within(1e-6f));
        assertThat(again[4]).isCloseTo(0.8f, within(1e-6f));
    }
}
