package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.render.Palette;
import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;

/** Fig. 1: the pattern pane painted without a window. */
class ScreenFigureTest {
    @Test
    void thePatternEditorPaintsThePiecesIntoAnImageWithoutAWindow() throws Exception {
        BufferedImage image = ScreenFigure.editorImage(DefaultScene.create().pattern(), 400, 300);
        int front = 0;
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                if (bluish(image.getRGB(x, y))) front++;
            }
        }
        // the four pieces fill a good part of the canvas in the front colour (translucent over the grid)
        assertThat(front).isGreaterThan(image.getWidth() * image.getHeight() / 20);
        FigureReport r = new ScreenFigure().run(QuickLab.get());
        assertThat(r.number("pieces")).isEqualTo(4);
        assertThat(r.number("seams")).isEqualTo(10);
    }

    /** Blue well above red, as the front colour {@link Palette#CLOTH_FRONT} is, alone or over the light grid. */
    private static boolean bluish(int rgb) {
        int r = (rgb >> 16) & 0xFF, b = rgb & 0xFF;
        return b > r + 30;
    }
}
