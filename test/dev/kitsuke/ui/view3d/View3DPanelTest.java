package dev.kitsuke.ui.view3d;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.render.Camera;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.util.ArrayList;
import java.util.List;
import org.joml.Vector3f;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

/** Without OpenGL the 3D pane says why and the rest goes on (no display needed). */
class View3DPanelTest {
    @Test
    void withNoGlThePanelSaysWhyAndStillTakesABody() {
        String before = System.getProperty("kitsuke.gl");
        System.setProperty("kitsuke.gl", "none");
        View3DPanel panel;
        try {
            panel = View3DPanel.open();
        } finally {
            if (before == null) System.clearProperty("kitsuke.gl");
            else System.setProperty("kitsuke.gl", before);
        }
        assertThat(panel.renderer()).isNull();
        assertThat(panel.unavailableReason()).contains("none asked for").doesNotContain("\n");
        // the rest works: a body can be set, the camera frames it, nothing is drawn by GL
        panel.setBody(new TriMesh(new float[] {0, 0, 0, 1, 0, 0, 0, 2, 0}, new int[] {0, 1, 2}));
        panel.setSize(400, 300);
        panel.requestFrame();
        assertThat(panel.snapshot()).isNull();
        BufferedImage img = new BufferedImage(400, 300, BufferedImage.TYPE_INT_RGB);
        panel.paint(img.getGraphics());
        // the message is painted: some pixels are much lighter than the dark background
        int light = 0;
        for (int y = 0; y < 300; y++) for (int x = 0; x < 400; x++) if ((img.getRGB(x, y) & 0xFF) > 0xA0) light++;
        assertThat(light).isGreaterThan(50);
    }

    private static MouseEvent mouse(View3DPanel p, int id, int x, int y, int modifiers, int button) {
        return new MouseEvent(p, id, 0L, modifiers, x, y, 1, false, button);
    }

    @Test
    void theActiveToolGetsTheLeftButtonAndTheRightButtonStillTurnsTheView() {
        View3DPanel panel = View3DPanel.open();
        Assumptions.assumeTrue(panel.renderer() != null, () -> "no GL: " + panel.unavailableReason());
        try {
            panel.setSize(400, 400);
            panel.setBody(new TriMesh(new float[] {-0.5f, 0, 0, 0.5f, 0, 0, 0, 1.7f, 0.2f}, new int[] {0, 1, 2}));
            List<String> got = new ArrayList<>();
            panel.setTool(new View3DTool() {
                @Override
                public void pressed(MouseEvent e, Camera c) {
                    Vector3f o = new Vector3f(), d = new Vector3f();
                    c.ray(e.getX(), e.getY(), o, d);
                    got.add("pressed " + (d.z < 0 ? "into the scene" : "away"));
                }

                @Override
                public void dragged(MouseEvent e, Camera c) {
                    got.add("dragged");
                }

                @Override
                public void released(MouseEvent e, Camera c) {
                    got.add("released");
                }
            });
            Vector3f before = panel.camera().update(400, 400).project(0, 0.85f, 0.2f, new Vector3f());
            panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_PRESSED, 200, 200, InputEvent.BUTTON1_DOWN_MASK, MouseEvent.BUTTON1));
            panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_DRAGGED, 260, 200, InputEvent.BUTTON1_DOWN_MASK, MouseEvent.BUTTON1));
            panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_RELEASED, 260, 200, 0, MouseEvent.BUTTON1));
            assertThat(got).containsExactly("pressed into the scene", "dragged", "released");
            Vector3f after = panel.camera().update(400, 400).project(0, 0.85f, 0.2f, new Vector3f());
            assertThat(after.x).isEqualTo(before.x);

            panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_PRESSED, 200, 200, InputEvent.BUTTON3_DOWN_MASK, MouseEvent.BUTTON3));
            panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_DRAGGED, 260, 200, InputEvent.BUTTON3_DOWN_MASK, MouseEvent.BUTTON3));
            panel.dispatchEvent(mouse(panel, MouseEvent.MOUSE_RELEASED, 260, 200, 0, MouseEvent.BUTTON3));
            assertThat(got).hasSize(3);
            Vector3f turned = panel.camera().update(400, 400).project(0, 0.85f, 0.2f, new Vector3f());
            assertThat(turned.x).isGreaterThan(before.x + 5);
        } finally {
            panel.dispose();
        }
    }
}
