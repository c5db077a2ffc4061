package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import org.junit.jupiter.api.Test;

/** Labels asked for at the same place go to free places nearby, and a free label stays where it is asked. */
class LabelPlacerTest {
    @Test
    void labelsAskedForAtOnePlaceStackWithoutOverlapping() {
        Graphics2D g = new BufferedImage(400, 300, BufferedImage.TYPE_INT_ARGB).createGraphics();
        try {
            LabelPlacer labels = new LabelPlacer();
            String text = "9: 12.2 | 12.2 cm";
            double h = g.getFontMetrics(EditorStyle.FONT).getAscent() + g.getFontMetrics(EditorStyle.FONT).getDescent() + 3;
            double first = labels.paint(g, text, 200, 150, EditorStyle.LABEL, EditorStyle.FONT);
            double second = labels.paint(g, "10: 12.2 | 12.2 cm", 205, 150, EditorStyle.LABEL, EditorStyle.FONT);
            double third = labels.paint(g, text, 200, 150, EditorStyle.LABEL, EditorStyle.FONT);
            assertThat(first).isEqualTo(150);
            assertThat(Math.abs(second - first)).isGreaterThanOrEqualTo(h);
            assertThat(Math.abs(third - first)).isGreaterThanOrEqualTo(h);
            assertThat(Math.abs(third - second)).isGreaterThanOrEqualTo(h);
            // far from the others: where asked
            assertThat(labels.paint(g, text, 60, 30, EditorStyle.LABEL, EditorStyle.FONT)).isEqualTo(30);
        } finally {
            g.dispose();
        }
    }

    @Test
    void aLabelAskedForOnAKeptPlaceGoesBesideIt() {
        Graphics2D g = new BufferedImage(400, 300, BufferedImage.TYPE_INT_ARGB).createGraphics();
        try {
            LabelPlacer labels = new LabelPlacer();
            // a stroke's number disc at (200, 150)
            labels.reserve(189, 139, 22, 22);
            double h = g.getFontMetrics(EditorStyle.BOLD).getAscent() + g.getFontMetrics(EditorStyle.BOLD).getDescent() + 3;
            double y = labels.paint(g, "right_sleeve_b  \u00b7  back side up", 200, 150, EditorStyle.LABEL, EditorStyle.BOLD);
            assertThat(Math.abs(y - 150)).isGreaterThanOrEqualTo(11 + h / 2);
        } finally {
            g.dispose();
        }
    }
}
