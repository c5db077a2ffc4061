package dev.kitsuke.render;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.joml.Vector3f;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/** Camera math, no GL needed. */
class CameraTest {
    /** A body-like box: 1 m wide, 1.7 m tall, 0.4 m deep, feet at y = 0. */
    private static final float[] BOX = {-0.5f, 0f, -0.2f, 0.5f, 1.7f, 0.2f};

    private static Camera framed(ViewPreset preset, int w, int h) {
        Camera c = new Camera();
        c.frame(BOX);
        c.preset(preset);
        return c.update(w, h);
    }

    @ParameterizedTest
    @EnumSource(ViewPreset.class)
    void presetsKeepEveryCornerInViewAndFillIt(ViewPreset preset) {
        for (int[] size : new int[][] {{400, 800}, {800, 400}, {500, 500}}) {
            Camera c = framed(preset, size[0], size[1]);
            float minX = Float.MAX_VALUE, maxX = -Float.MAX_VALUE, minY = Float.MAX_VALUE, maxY = -Float.MAX_VALUE;
            Vector3f p = new Vector3f();
            for (int k = 0; k < 8; k++) {
                c.project((k & 1) == 0 ? BOX[0] : BOX[3], (k & 2) == 0 ? BOX[1] : BOX[4], (k & 4) == 0 ? BOX[2] : BOX[5], p);
                assertThat(p.x).isBetween(0f, size[0] - 1f);
                assertThat(p.y).isBetween(0f, size[1] - 1f);
                assertThat(p.z).isBetween(0f, 1f);
                minX = Math.min(minX, p.x);
                maxX = Math.max(maxX, p.x);
                minY = Math.min(minY, p.y);
                maxY = Math.max(maxY, p.y);
            }
            // framed, not lost in the middle: one of the two extents nearly fills the viewport
            assertThat(Math.max((maxX - minX) / size[0], (maxY - minY) / size[1])).isGreaterThan(0.8f);
        }
    }

    @Test
    void frontLooksAtTheFaceAndBackMirrorsIt() {
        Vector3f left = new Vector3f();
        // the body's left hand (+X) is on the screen's right from the front, on its left from the back
        framed(ViewPreset.FRONT, 400, 400).project(0.5f, 0.85f, 0f, left);
        assertThat(left.x).isGreaterThan(200f);
        framed(ViewPreset.BACK, 400, 400).project(0.5f, 0.85f, 0f, left);
        assertThat(left.x).isLessThan(200f);
        // from the side (+X) the front (+Z) is on the screen's left
        Vector3f nose = framed(ViewPreset.SIDE, 400, 400).project(0f, 0.85f, 0.2f, new Vector3f());
        assertThat(nose.x).isLessThan(200f);
        // nearer the camera means a smaller depth
        Camera front = framed(ViewPreset.FRONT, 400, 400);
        float near = front.project(0, 0.85f, 0.2f, new Vector3f()).z, far = front.project(0, 0.85f, -0.2f, new Vector3f()).z;
        assertThat(near).isLessThan(far);
    }

    @Test
    void theRayThroughAPixelPassesThroughWhatIsDrawnThere() {
        Camera c = framed(ViewPreset.FRONT, 640, 480);
        c.rotate(320, 240, 400, 200);
        c.update(640, 480);
        Vector3f screen = c.project(0.3f, 1.2f, 0.1f, new Vector3f());
        Vector3f o = new Vector3f(), d = new Vector3f();
        c.ray(screen.x, screen.y, o, d);
        assertThat(d.length()).isCloseTo(1f, within(1e-5f));
        // distance from the point to the ray
        Vector3f op = new Vector3f(0.3f, 1.2f, 0.1f).sub(o);
        float dist = op.sub(d.mul(op.dot(d), new Vector3f())).length();
        assertThat(dist).isLessThan(1e-3f);
    }

    @Test
    void panMovesTheSceneWithTheCursor() {
        Camera c = framed(ViewPreset.FRONT, 400, 400);
        Vector3f before = c.project(0, 0.85f, 0, new Vector3f());
        c.pan(30, -20);
        Vector3f after = c.update(400, 400).project(0, 0.85f, 0, new Vector3f());
        assertThat(after.x - before.x).isCloseTo(30f, within(0.5f));
        assertThat(after.y - before.y).isCloseTo(-20f, within(0.5f));
    }

    @Test
    void dragTurnsTheSceneTheWayTheCursorGoesAndResetUndoesIt() {
        Camera c = framed(ViewPreset.FRONT, 400, 400);
        Vector3f nose = new Vector3f();
        c.project(0, 0.85f, 0.2f, nose);
        float x0 = nose.x;
        c.rotate(200, 200, 260, 200);
        c.update(400, 400).project(0, 0.85f, 0.2f, nose);
        // a point in front of the centre follows a rightward drag
        assertThat(nose.x).isGreaterThan(x0 + 5);
        c.reset();
        c.update(400, 400).project(0, 0.85f, 0.2f, nose);
        assertThat(nose.x).isCloseTo(x0, within(1e-3f));
    }

    @Test
    void wheelZoomsInAndOut() {
        Camera c = framed(ViewPreset.FRONT, 400, 400);
        Vector3f head = c.project(0, 1.7f, 0, new Vector3f());
        float h0 = 200 - head.y;
        c.zoom(3);
        c.update(400, 400).project(0, 1.7f, 0, head);
        assertThat(200 - head.y).isGreaterThan(h0 * 1.2f);
        c.zoom(-6);
        c.update(400, 400).project(0, 1.7f, 0, head);
        assertThat(200 - head.y).isLessThan(h0 * 0.85f);
    }
}
