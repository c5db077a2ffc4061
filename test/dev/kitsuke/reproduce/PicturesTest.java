package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.render.GlUnavailableException;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Pictures of a figure, offscreen; skipped without OpenGL. */
class PicturesTest {
    @Test
    void aDrawingLabWritesTheFiguresPanelsSideBySide(@TempDir Path dir) throws Exception {
        Pictures pictures;
        try {
            pictures = Pictures.open(dir, 120, 150);
        } catch (GlUnavailableException e) {
            Assumptions.abort("no OpenGL: " + e.getMessage());
            return;
        }
        try (Pictures p = pictures) {
            FigureReport r = new RollUpFigure().run(QuickLab.get().drawing(p));
            assertThat(r.pictures()).containsExactly("fig7.png");
            BufferedImage image = ImageIO.read(dir.resolve("fig7.png").toFile());
            assertThat(image.getWidth()).isEqualTo(240);
            assertThat(image.getHeight()).isGreaterThan(150);
            // the cloth is drawn: the two panels differ
            int differ = 0;
            for (int y = 0; y < 150; y++) {
                for (int x = 0; x < 120; x++) if (image.getRGB(x, y) != image.getRGB(x + 120, y)) differ++;
            }
            assertThat(differ).isGreaterThan(50);
        }
    }
}
