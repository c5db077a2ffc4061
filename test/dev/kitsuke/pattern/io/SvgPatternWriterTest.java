package dev.kitsuke.pattern.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.pattern.DefaultPatterns;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SvgPatternWriterTest {
    @Test
    void defaultTshirtRoundTripsThroughSvg(@TempDir Path dir) throws Exception {
        Pattern p = DefaultPatterns.tshirt();
        Path file = dir.resolve("tshirt.svg");
        SvgPatternWriter.write(p, file);
        Pattern back = SvgPatternReader.read(file);
        assertThat(back.pieces()).extracting(Piece::name).containsExactly("front", "back", "left sleeve", "right sleeve");
        for (int i = 0; i < p.pieces().size(); i++) {
            Piece a = p.pieces().get(i), b = back.pieces().get(i);
            assertThat(b.outline().size()).isEqualTo(a.outline().size());
            assertThat(b.outline().area()).isCloseTo(a.outline().area(), within(1e-6 * a.outline().area()));
            assertThat(b.outline().perimeter()).isCloseTo(a.outline().perimeter(), within(1e-6));
        }
        // the layout is kept: piece centres keep their distances
        double dx = back.pieces().get(1).tx() - back.pieces().get(0).tx();
        assertThat(dx).isCloseTo(p.pieces().get(1).tx() - p.pieces().get(0).tx(), within(1e-6));
        String svg = Files.readString(file);
        assertThat(svg).contains("class=\"stroke\" data-order=\"1\"").contains("class=\"seam\"").contains("class=\"grain\"");
        assertThat(svg.split("class=\"seam\"", -1)).hasSize(p.seams().size() + 1);
    }

    @Test
    void flippedPiecesShowTheBackColourAndNamesAreEscaped() {
        Piece a = new Piece("a<&>\"", dev.kitsuke.pattern.Outline.polygon(0, 0, 0.1, 0, 0.1, 0.1)).withFlipped(true);
        String svg = SvgPatternWriter.toSvg(new Pattern(List.of(a)));
        assertThat(svg).contains("fill=\"" + SvgPatternWriter.BACK_FILL + "\"").contains("id=\"a&lt;&amp;&gt;&quot;\"");
        Pattern back = SvgPatternReader.read(svg.getBytes(java.nio.charset.StandardCharsets.UTF_8), "x.svg", SvgPatternReader.Options.DEFAULT);
        assertThat(back.pieces().get(0).name()).isEqualTo("a<&>\"");
        assertThat(back.pieces().get(0).flipped()).isTrue();
        assertThat(back.pieces().get(0).outline().area()).isCloseTo(0.005, within(1e-9));
    }
}
