package dev.kitsuke.ui.view3d;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.wrap.StrokeSet;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import org.joml.Vector3f;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** Stroke numbers in the 3D view go where the view shows the stroke (no display needed). */
class StrokeLayerTest {
    private static Body body;
    private static StrokeLayer layer;

    @BeforeAll
    static void defaultScene() {
        body = BodyLoader.loadDefault(new ArrayList<>());
        layer = new StrokeLayer(body);
        layer.set(StrokeSet.ofBody(DefaultScene.create().bodyStrokes()), null, null);
    }

    private static Camera camera(ViewPreset preset) {
        Camera c = new Camera();
        c.frame(body.bounds(new float[6]));
        c.preset(preset);
        return c.update(600, 600);
    }

    /** The strokes (1-based numbers) that get a number in a view. */
    private static List<Integer> numbered(Camera c) {
        List<Integer> out = new ArrayList<>();
        float[] spot = new float[2];
        for (int k = 0; k < 4; k++) if (layer.labelSpot(c, k, spot)) out.add(k + 1);
        return out;
    }

    @Test
    void fromTheFrontTheArmStrokesAlongTheSilhouetteAreNumberedAndTheBackStrokeIsNot() {
        // strokes 3 and 4 run along the top of the upper arms, just behind the outline seen from the front
        assertThat(numbered(camera(ViewPreset.FRONT))).containsExactly(1, 3, 4);
    }

    @Test
    void fromTheSideTheCentreFrontAndBackStrokesOnTheOutlineAreNumberedAndTheFarArmIsNot() {
        assertThat(numbered(camera(ViewPreset.SIDE))).containsExactly(1, 2, 3);
    }

    @Test
    void aStrokeSeenWholeIsNumberedAtItsStart() {
        Camera c = camera(ViewPreset.FRONT);
        float[] spot = new float[2];
        assertThat(layer.labelSpot(c, 0, spot)).isTrue();
        float[] start = DefaultScene.create().bodyStrokes().get(0);
        Vector3f s = c.project(start[0], start[1], start[2], new Vector3f());
        assertThat(Math.hypot(spot[0] - s.x, spot[1] - s.y)).isLessThan(3);
    }

    @Test
    void aNumberThatAGarmentComesToHideGoesAndComesBackWhenItMovesAway() {
        StrokeLayer own = new StrokeLayer(body);
        own.set(StrokeSet.ofBody(DefaultScene.create().bodyStrokes()), null, null);
        Camera c = camera(ViewPreset.FRONT);
        float[] spot = new float[2];
        assertThat(own.labelSpot(c, 0, spot)).isTrue();
        int x = Math.round(spot[0]), y = Math.round(spot[1]);
        assertThat(badgeAt(own, c, x, y)).isTrue();
        // a sheet 5 cm in front of the chest, then the same sheet 2 m to the side
        float[] b = body.bounds(new float[6]);
        float z = b[5] + 0.05f;
        int[] tri = {0, 1, 2, 0, 2, 3};
        own.clothMoved(new float[]{-1, 0, z, 1, 0, z, 1, 2, z, -1, 2, z}, tri);
        assertThat(badgeAt(own, c, x, y)).isFalse();
        own.clothMoved(new float[]{2, 0, z, 4, 0, z, 4, 2, z, 2, 2, z}, tri);
        assertThat(badgeAt(own, c, x, y)).isTrue();
    }

    /** Whether painting the layer over a clear 600 x 600 image covers pixel (x, y). */
    private static boolean badgeAt(StrokeLayer layer, Camera c, int x, int y) {
        BufferedImage img = new BufferedImage(600, 600, BufferedImage.TYPE_INT_ARGB);
        Graphics2D g = img.createGraphics();
        layer.paint(g, c);
        g.dispose();
        return (img.getRGB(x, y) >>> 24) != 0;
    }

    @Test
    void aClickPicksTheStrokeTheViewShowsNotOneBehindTheBody() {
        List<float[]> strokes = DefaultScene.create().bodyStrokes();
        // the centre back's stroke first, then the centre front's moved 1.5 cm aside: the front view sees them a few pixels apart
        float[] back = strokes.get(1), front = strokes.get(0).clone();
        for (int i = 0; i < front.length; i += 3) front[i] += 0.015f;
        StrokeLayer two = new StrokeLayer(body);
        two.set(StrokeSet.ofBody(List.of(back, front)), null, null);
        Camera c = camera(ViewPreset.FRONT);
        float[] mid = middle(front);
        Vector3f at = c.project(mid[0], mid[1], mid[2], new Vector3f());
        assertThat(two.strokeAt(c, at.x, at.y, 8)).isEqualTo(1);
        // right over the hidden one's line: the one shown beside it, not the hidden one
        float[] mb = middle(back);
        Vector3f hid = c.project(mb[0], mb[1], mb[2], new Vector3f());
        assertThat(two.strokeAt(c, hid.x, hid.y, 8)).isEqualTo(1);
        // from the back the back one shows, in front of the other
        Camera from = camera(ViewPreset.BACK);
        float[] m2 = middle(back);
        Vector3f at2 = from.project(m2[0], m2[1], m2[2], new Vector3f());
        assertThat(two.strokeAt(from, at2.x, at2.y, 8)).isEqualTo(0);
    }

    private static float[] middle(float[] line) {
        int k = line.length / 3 / 2;
        return new float[] {line[3 * k], line[3 * k + 1], line[3 * k + 2]};
    }
}
