package dev.kitsuke.pattern.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.DefaultPatterns;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import dev.kitsuke.pattern.Stroke2D;
import java.nio.charset.StandardCharsets;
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
    void strokesAndSeamsComeBackWithThePieces() {
        Pattern p = DefaultPatterns.tshirt();
        Pattern back = SvgPatternReader.read(SvgPatternWriter.toSvg(p).getBytes(StandardCharsets.UTF_8), "t.svg", SvgPatternReader.Options.DEFAULT);
        assertThat(back.seams()).hasSize(p.seams().size());
        for (int k = 0; k < p.seams().size(); k++) {
            Seam a = p.seams().get(k), b = back.seams().get(k);
            assertThat(List.of(b.pieceA(), b.edgeA(), b.pieceB(), b.edgeB())).isEqualTo(List.of(a.pieceA(), a.edgeA(), a.pieceB(), a.edgeB()));
            assertThat(new double[] {b.a0(), b.a1(), b.b0(), b.b1()}).containsExactly(a.a0(), a.a1(), a.b0(), a.b1());
            assertThat(b.reversed()).isEqualTo(a.reversed());
            assertThat(b.lengthsDiffer(back)).isFalse();
            assertThat(b.lengthA(back)).isCloseTo(a.lengthA(p), within(1e-6));
        }
        assertThat(back.strokes()).hasSize(p.strokes().size());
        for (int k = 0; k < p.strokes().size(); k++) {
            Stroke2D a = p.strokes().get(k), b = back.strokes().get(k);
            assertThat(b.piece()).isEqualTo(a.piece());
            assertThat(b.order()).isEqualTo(a.order());
            assertThat(b.pointCount()).isEqualTo(a.pointCount());
            // the frames differ (the reader centres each piece on its box): each point keeps its place on the piece
            Piece pa = p.pieces().get(a.piece()), pb = back.pieces().get(b.piece());
            for (int j = 0; j < a.pointCount(); j++) {
                assertThat(b.x(j) - pb.outline().vertexX(0)).isCloseTo(a.x(j) - pa.outline().vertexX(0), within(1e-6));
                assertThat(b.y(j) - pb.outline().vertexY(0)).isCloseTo(a.y(j) - pa.outline().vertexY(0), within(1e-6));
            }
        }
    }

    @Test
    void aDamagedSeamOrStrokeMarkIsRefusedWithItsPlace() {
        String svg = SvgPatternWriter.toSvg(DefaultPatterns.tshirt());
        String noPiece = svg.replaceFirst("data-piece-b=\"back\"", "data-piece-b=\"bak\"");
        assertThatThrownBy(() -> SvgPatternReader.read(noPiece.getBytes(StandardCharsets.UTF_8), "t.svg", SvgPatternReader.Options.DEFAULT))
                .isInstanceOf(BadInputException.class).hasMessageContaining("t.svg: <path>").hasMessageContaining("names no piece: \"bak\"");
        String huge = svg.replaceFirst("<path class=\"stroke\"", "<path transform=\"scale(1e40)\" class=\"stroke\"");
        assertThatThrownBy(() -> SvgPatternReader.read(huge.getBytes(StandardCharsets.UTF_8), "t.svg", SvgPatternReader.Options.DEFAULT))
                .isInstanceOf(BadInputException.class).hasMessageContaining("t.svg: <path>");
        String badEdge = svg.replaceFirst("data-edge-a=\"1\"", "data-edge-a=\"99\"");
        assertThatThrownBy(() -> SvgPatternReader.read(badEdge.getBytes(StandardCharsets.UTF_8), "t.svg", SvgPatternReader.Options.DEFAULT))
                .isInstanceOf(BadInputException.class).hasMessageContaining("data-edge-a must be a whole number from 0 to 7");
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
