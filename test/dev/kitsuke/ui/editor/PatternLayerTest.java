package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Stroke2D;
import java.awt.Graphics2D;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The pattern's labels keep clear of the strokes' numbers (no display needed). */
class PatternLayerTest {
    @Test
    void aPieceNameMovesOffAStrokeNumberAtThePiecesMiddleAndTheNumberShows() {
        // "front" spans x 0..0.2, y 0..0.3; its name goes at its middle (0.1, 0.15), where the stroke starts
        Pattern p = Fixtures.twoRects().withStrokes(List.of(new Stroke2D(0, new float[] {0, 0, 0, 0.1f}, 1)));
        FakeEditor ed = new FakeEditor(p);
        ViewTransform view = new ViewTransform();
        view.fit(0, 0, 0.5, 0.3, 600, 400);
        BufferedImage img = new BufferedImage(600, 400, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = img.createGraphics();
        new PatternLayer(ed, new MeshOverlay(s -> { }, () -> { })).paint(g, view);
        g.dispose();
        Point2D c = view.toScreen(0.1, 0.15, new Point2D.Double());
        Point2D bare = view.toScreen(0.03, 0.15, new Point2D.Double());
        int x = (int) Math.round(c.getX()), y = (int) Math.round(c.getY());
        // the disc, beside its digit, in the stroke colour
        assertThat(img.getRGB(x - 7, y) & 0xFFFFFF).isEqualTo(EditorStyle.STROKE.getRGB() & 0xFFFFFF);
        // either side of the disc the piece's fill, as far from everything: the name is not there
        int fill = img.getRGB((int) Math.round(bare.getX()), y);
        assertThat(img.getRGB(x - 16, y)).isEqualTo(fill);
        assertThat(img.getRGB(x + 16, y)).isEqualTo(fill);
    }
}
