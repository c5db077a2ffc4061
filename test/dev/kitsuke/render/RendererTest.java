package dev.kitsuke.render;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.mesh.TriMesh;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Headless frames checked pixel by pixel (EGL or OSMesa without a display). Skips when this
 * machine has no OpenGL 3.3 at all.
 */
class RendererTest {
    private static final int W = 240;
    private static final int H = 300;
    private static Renderer renderer;
    private static TriMesh body;

    @BeforeAll
    static void open() throws Exception {
        try {
            renderer = Renderer.open();
        } catch (GlUnavailableException e) {
            Assumptions.abort("no OpenGL: " + e.getMessage());
        }
        body = ObjReader.read(Path.of("models/makehuman-default-apose.obj")).mesh();
    }

    @AfterAll
    static void close() {
        if (renderer != null) renderer.close();
    }

    private static Camera camera(float[] bounds, ViewPreset preset) {
        Camera c = new Camera();
        c.frame(bounds);
        c.preset(preset);
        return c;
    }

    private static int rgb(BufferedImage img, int x, int y) {
        return img.getRGB(x, y) & 0xFFFFFF;
    }

    private static int countNot(BufferedImage img, int background) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) for (int x = 0; x < img.getWidth(); x++) if (rgb(img, x, y) != background) n++;
        return n;
    }

    /** Width in pixels of the silhouette on one row. */
    private static int rowWidth(BufferedImage img, int y) {
        int min = Integer.MAX_VALUE, max = -1;
        for (int x = 0; x < img.getWidth(); x++) {
            if (rgb(img, x, y) != Palette.BACKGROUND_3D) {
                min = Math.min(min, x);
                max = Math.max(max, x);
            }
        }
        return max < 0 ? 0 : max - min + 1;
    }

    @Test
    void theBodyIsDrawnShadedAndFramedFromEachSide() throws Exception {
        renderer.clearCloth();
        renderer.setOverlay(Overlay.EMPTY);
        renderer.setBody(body);
        float[] b = body.bounds(new float[6]);
        BufferedImage front = renderer.renderImage(camera(b, ViewPreset.FRONT), W, H);
        BufferedImage back = renderer.renderImage(camera(b, ViewPreset.BACK), W, H);
        BufferedImage side = renderer.renderImage(camera(b, ViewPreset.SIDE), W, H);
        Files.createDirectories(Path.of("target"));
        PngCapture.write(front, Path.of("target/render-test-front.png"));

        // corners are background, the belly is body
        assertThat(rgb(front, 0, 0)).isEqualTo(Palette.BACKGROUND_3D);
        assertThat(rgb(front, W - 1, H - 1)).isEqualTo(Palette.BACKGROUND_3D);
        assertThat(rgb(front, W / 2, H / 2)).isNotEqualTo(Palette.BACKGROUND_3D);
        // framed: the silhouette spans most of the height, touching neither edge
        int top = H, bottom = -1;
        for (int y = 0; y < H; y++) {
            if (rowWidth(front, y) > 0) {
                top = Math.min(top, y);
                bottom = y;
            }
        }
        assertThat(top).isGreaterThan(0);
        assertThat(bottom).isLessThan(H - 1);
        assertThat(bottom - top).isGreaterThan((int) (0.8 * H));
        // shaded: many different tones on the body, and lit (not black)
        Set<Integer> tones = new HashSet<>();
        for (int y = 0; y < H; y++) for (int x = 0; x < W; x++) if (rgb(front, x, y) != Palette.BACKGROUND_3D) tones.add(rgb(front, x, y));
        assertThat(tones.size()).isGreaterThan(200);
        int belly = rgb(front, W / 2, H / 2);
        assertThat(((belly >> 16) & 0xFF) + ((belly >> 8) & 0xFF) + (belly & 0xFF)).isGreaterThan(3 * 110);
        // side view: arms seen edge-on, so the shoulder row is much narrower than from the front
        int shoulders = top + (bottom - top) / 5;
        assertThat(rowWidth(side, shoulders)).isLessThan(rowWidth(front, shoulders) * 2 / 3);
        // back and front silhouettes are nearly mirror images (perspective differs a little), the shading is not
        assertThat(Math.abs(rowWidth(back, H / 2) - rowWidth(front, H / 2))).isLessThanOrEqualTo(Math.max(4, rowWidth(front, H / 2) / 15));
        assertThat(countDifferent(front, back)).isGreaterThan(1000);
    }

    @Test
    void bonesShowThroughTheBodyLitFromOutside() throws Exception {
        renderer.clearCloth();
        renderer.setOverlay(Overlay.EMPTY);
        renderer.setBody(body);
        float[] b = body.bounds(new float[6]);
        Camera cam = camera(b, ViewPreset.FRONT);
        BufferedImage plain = renderer.renderImage(cam, W, H);
        // a vertical spine capsule through the torso, 6 cm thick
        renderer.setBones(new float[] {0f, 0.95f, 0.02f, 0f, 1.35f, 0.02f, 0.03f});
        renderer.setWireframe(true);
        BufferedImage bones = renderer.renderImage(cam, W, H);
        renderer.setBones(null);
        renderer.setWireframe(false);
        PngCapture.write(bones, Path.of("target/render-test-bones.png"));
        org.joml.Vector3f chest = cam.project(0f, 1.15f, 0.02f, new org.joml.Vector3f());
        int c = rgb(bones, Math.round(chest.x), Math.round(chest.y));
        int r = (c >> 16) & 0xFF, g = (c >> 8) & 0xFF, bl = c & 0xFF;
        // yellow, and bright where its outward normal faces the light (a wrong winding would be dark)
        assertThat(r).as("%06x", c).isGreaterThan(bl + 60);
        assertThat(g).as("%06x", c).isGreaterThan(bl + 40);
        assertThat(r + g + bl).isGreaterThan(3 * 120);
        assertThat(c).isNotEqualTo(rgb(plain, Math.round(chest.x), Math.round(chest.y)));
        // the wireframe darkens some body pixels
        assertThat(countDark(bones)).isGreaterThan(countDark(plain) + 100);
    }

    private static int countDifferent(BufferedImage a, BufferedImage b) {
        int n = 0;
        for (int y = 0; y < a.getHeight(); y++) for (int x = 0; x < a.getWidth(); x++) if (a.getRGB(x, y) != b.getRGB(x, y)) n++;
        return n;
    }

    /** A flat 1 m square in the plane z = 0, facing +Z, as a 4x4 grid of quads. */
    private static float[] squarePositions(float dx) {
        float[] pos = new float[5 * 5 * 3];
        for (int j = 0; j < 5; j++) {
            for (int i = 0; i < 5; i++) {
                int v = 3 * (5 * j + i);
                pos[v] = -0.5f + 0.25f * i + dx;
                pos[v + 1] = 0.25f * j;
                pos[v + 2] = 0f;
            }
        }
        return pos;
    }

    private static int[] squareTriangles() {
        int[] tri = new int[4 * 4 * 6];
        int t = 0;
        for (int j = 0; j < 4; j++) {
            for (int i = 0; i < 4; i++) {
                int a = 5 * j + i, b = a + 1, c = a + 6, d = a + 5;
                // counter-clockwise seen from +Z
                tri[t++] = a;
                tri[t++] = b;
                tri[t++] = c;
                tri[t++] = a;
                tri[t++] = c;
                tri[t++] = d;
            }
        }
        return tri;
    }

    private static boolean bluish(int c) {
        return (c & 0xFF) > ((c >> 16) & 0xFF) + 30;
    }

    private static boolean orangeish(int c) {
        return ((c >> 16) & 0xFF) > (c & 0xFF) + 30;
    }

    @Test
    void clothShowsItsFrontColourFromTheFrontAndItsBackColourFromBehind() {
        renderer.setBody(null);
        renderer.setOverlay(Overlay.EMPTY);
        renderer.setCloth(squareTriangles(), squarePositions(0));
        float[] bounds = {-0.5f, 0f, -0.1f, 0.5f, 1f, 0.1f};
        BufferedImage front = renderer.renderImage(camera(bounds, ViewPreset.FRONT), W, H);
        BufferedImage back = renderer.renderImage(camera(bounds, ViewPreset.BACK), W, H);
        int cf = rgb(front, W / 2, H / 2), cb = rgb(back, W / 2, H / 2);
        // the int[] path gives the very same pixels as the image path
        int[] argb = renderer.renderArgb(camera(bounds, ViewPreset.FRONT), W, H, new int[W * H]);
        assertThat(argb).containsExactly(front.getRGB(0, 0, W, H, null, 0, W));
        assertThat(bluish(cf)).as("front %06x", cf).isTrue();
        assertThat(orangeish(cb)).as("back %06x", cb).isTrue();
    }

    @Test
    void movingClothPositionsMovesTheClothAndTriangleColoursOverrideTheSides() {
        renderer.setBody(null);
        renderer.setOverlay(Overlay.EMPTY);
        renderer.setCloth(squareTriangles(), squarePositions(0));
        float[] bounds = {-1f, 0f, -0.1f, 1f, 1f, 0.1f};
        Camera cam = camera(bounds, ViewPreset.FRONT);
        BufferedImage before = renderer.renderImage(cam, W, H);
        renderer.setClothPositions(squarePositions(0.7f));
        BufferedImage after = renderer.renderImage(cam, W, H);
        // the square's left edge moved right by 0.7 m: the pixel just inside the old left edge is empty now
        int y = H / 2;
        int leftBefore = firstNonBackground(before, y), leftAfter = firstNonBackground(after, y);
        assertThat(leftAfter - leftBefore).isGreaterThan(W / 5);

        int[] green = new int[squareTriangles().length / 3];
        java.util.Arrays.fill(green, 0x00C000);
        renderer.setClothTriangleColors(green);
        BufferedImage colored = renderer.renderImage(cam, W, H);
        int c = rgb(colored, leftAfter + 10, y);
        assertThat(((c >> 8) & 0xFF)).as("%06x", c).isGreaterThan(((c >> 16) & 0xFF) + 40);
        renderer.setClothTriangleColors(null);
        assertThat(bluish(rgb(renderer.renderImage(cam, W, H), leftAfter + 10, y))).isTrue();
    }

    private static int firstNonBackground(BufferedImage img, int y) {
        for (int x = 0; x < img.getWidth(); x++) if (rgb(img, x, y) != Palette.BACKGROUND_3D) return x;
        return -1;
    }

    @Test
    void overlayLinesAndPointsAndTheWireframeAreDrawnOverSurfaces() {
        renderer.setBody(null);
        renderer.setCloth(squareTriangles(), squarePositions(0));
        float[] bounds = {-0.5f, 0f, -0.1f, 0.5f, 1f, 0.1f};
        Camera cam = camera(bounds, ViewPreset.FRONT);
        renderer.setOverlay(Overlay.EMPTY);
        renderer.setWireframe(false);
        BufferedImage plain = renderer.renderImage(cam, W, H);
        renderer.setWireframe(true);
        BufferedImage wire = renderer.renderImage(cam, W, H);
        renderer.setWireframe(false);
        assertThat(countDark(wire) - countDark(plain)).isGreaterThan(200);

        // a red line lying on the cloth, and a yellow pin in its middle
        renderer.setOverlay(Overlay.builder()
                .polyline(new float[] {-0.4f, 0.3f, 0f, 0.4f, 0.3f, 0f}, 0xFF0000, 3f)
                .points(new float[] {0f, 0.7f, 0f}, 0xFFFF00, 12f)
                .build());
        BufferedImage marked = renderer.renderImage(cam, W, H);
        Vector3fHolder p = new Vector3fHolder(cam, 0f, 0.3f, 0f);
        int line = rgb(marked, p.x, p.y);
        assertThat((line >> 16) & 0xFF).as("%06x", line).isGreaterThan(200);
        assertThat(line & 0xFF).isLessThan(80);
        Vector3fHolder q = new Vector3fHolder(cam, 0f, 0.7f, 0f);
        int pin = rgb(marked, q.x, q.y);
        assertThat(pin & 0xFF).as("%06x", pin).isLessThan(80);
        assertThat((pin >> 8) & 0xFF).isGreaterThan(200);
        renderer.setOverlay(Overlay.EMPTY);
    }

    /** Where a world point lands in the last frame of a camera. */
    private static final class Vector3fHolder {
        final int x;
        final int y;

        Vector3fHolder(Camera cam, float wx, float wy, float wz) {
            org.joml.Vector3f s = cam.project(wx, wy, wz, new org.joml.Vector3f());
            x = Math.round(s.x - 0.5f);
            y = Math.round(s.y - 0.5f);
        }
    }

    private static int countDark(BufferedImage img) {
        int n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int c = rgb(img, x, y);
                if (((c >> 16) & 0xFF) + ((c >> 8) & 0xFF) + (c & 0xFF) < 3 * 60) n++;
            }
        }
        return n;
    }
}
