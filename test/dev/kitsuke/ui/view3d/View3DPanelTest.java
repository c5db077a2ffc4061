package dev.kitsuke.ui.view3d;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.mesh.TriMesh;
import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;

/** Without OpenGL the 3D pane says why and the rest goes on (no display needed). */
class View3DPanelTest {
    @Test
    void withNoGlThePanelSaysWhyAndStillTakesABody() {
        String before = System.getProperty("kitsuke.gl");
        System.setProperty("kitsuke.gl", "none-such");
        View3DPanel panel;
        try {
            panel = View3DPanel.open();
        } finally {
            if (before == null) System.clearProperty("kitsuke.gl");
            else System.setProperty("kitsuke.gl", before);
        }
        assertThat(panel.renderer()).isNull();
        assertThat(panel.unavailableReason()).contains("unknown kind 'none-such'").doesNotContain("\n");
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
}
