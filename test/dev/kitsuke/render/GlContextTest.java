package dev.kitsuke.render;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.mesh.TriMesh;
import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Each kind of context on its own (chosen with {@code kitsuke.gl}), so the display-less paths are
 * checked even when the tests run under a display: each draws the body with the same silhouette as
 * the first kind that works.
 */
class GlContextTest {
    private static final int W = 120;
    private static final int H = 160;
    private static boolean[] reference;

    @ParameterizedTest
    @ValueSource(strings = {"egl", "osmesa", "glfw"})
    void eachKindDrawsTheSameSilhouette(String kind) throws Exception {
        Assumptions.assumeTrue(!kind.equals("glfw") || System.getenv("DISPLAY") != null, "no display for GLFW");
        String before = System.getProperty("kitsuke.gl");
        System.setProperty("kitsuke.gl", kind);
        Renderer renderer;
        try {
            renderer = Renderer.open();
        } catch (GlUnavailableException e) {
            Assumptions.abort(kind + " unavailable: " + e.getMessage());
            return;
        } finally {
            if (before == null) System.clearProperty("kitsuke.gl");
            else System.setProperty("kitsuke.gl", before);
        }
        try {
            assertThat(renderer.description()).contains("OpenGL");
            TriMesh body = ObjReader.read(Path.of("models/makehuman-default-apose.obj")).mesh();
            renderer.setBody(body);
            Camera cam = new Camera();
            cam.frame(body.bounds(new float[6]));
            int[] argb = renderer.renderArgb(cam, W, H, new int[W * H]);
            boolean[] mask = new boolean[W * H];
            int n = 0;
            for (int i = 0; i < mask.length; i++) {
                mask[i] = (argb[i] & 0xFFFFFF) != Palette.BACKGROUND_3D;
                if (mask[i]) n++;
            }
            assertThat(n).isGreaterThan(W * H / 20);
            if (reference == null) {
                reference = mask;
                return;
            }
            int differ = 0;
            for (int i = 0; i < mask.length; i++) if (mask[i] != reference[i]) differ++;
            assertThat(differ).as("pixels where %s's silhouette differs", kind).isLessThan(W * H / 100);
        } finally {
            renderer.close();
        }
    }

    /** The 3D view and an export each hold a renderer: closing one must leave the other drawing. */
    @Test
    void closingOneRendererLeavesAnotherDrawing() throws Exception {
        Renderer first;
        try {
            first = Renderer.open();
        } catch (GlUnavailableException e) {
            Assumptions.abort("no OpenGL: " + e.getMessage());
            return;
        }
        TriMesh body = ObjReader.read(Path.of("models/makehuman-default-apose.obj")).mesh();
        Camera cam = new Camera();
        cam.frame(body.bounds(new float[6]));
        try {
            first.setBody(body);
            int[] before = first.renderArgb(cam, W, H, new int[W * H]);
            Renderer second = Renderer.open();
            second.setBody(body);
            int[] other = second.renderArgb(cam, W, H, new int[W * H]);
            second.close();
            int[] after = first.renderArgb(cam, W, H, new int[W * H]);
            assertThat(other).as("the second renderer draws what the first does").isEqualTo(before);
            assertThat(after).as("the first renderer after the second closed").isEqualTo(before);
        } finally {
            first.close();
        }
    }
}
