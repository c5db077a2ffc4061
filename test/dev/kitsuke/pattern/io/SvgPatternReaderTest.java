package dev.kitsuke.pattern.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.MeshInvariants;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesher;
import dev.kitsuke.pattern.Piece;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

class SvgPatternReaderTest {
    static final Path TEAGAN = Path.of(System.getProperty("user.dir")).resolve("../shared/patterns/freesewing-teagan-tshirt.svg");

    static Pattern svg(String body) {
        return SvgPatternReader.read(body.getBytes(StandardCharsets.UTF_8), "t.svg", SvgPatternReader.Options.DEFAULT);
    }

    private static double[] bounds(Outline o) {
        double[] xy = o.densify(1e-3, 16);
        double[] b = {1e9, 1e9, -1e9, -1e9};
        for (int i = 0; i < xy.length; i += 2) {
            b[0] = Math.min(b[0], xy[i]);
            b[1] = Math.min(b[1], xy[i + 1]);
            b[2] = Math.max(b[2], xy[i]);
            b[3] = Math.max(b[3], xy[i + 1]);
        }
        return b;
    }

    @Test
    void teaganUnfoldsFrontAndBackAndCutsTwoSleeves() {
        Assumptions.assumeTrue(Files.exists(TEAGAN), "shared patterns absent");
        Pattern p = SvgPatternReader.read(TEAGAN);
        assertThat(p.pieces()).extracting(Piece::name)
                .containsExactly("teagan.front", "teagan.back", "teagan.sleeve", "teagan.sleeve mirrored");
        Piece front = p.pieces().get(0);
        // the fabric path's half spans x 0..280 mm, y 10..690 mm: unfolded, 560 mm wide, symmetric about x = 0
        double[] b = bounds(front.outline());
        assertThat(b[0]).isCloseTo(-0.280, within(1e-4));
        assertThat(b[2]).isCloseTo(0.280, within(1e-4));
        assertThat(b[3] - b[1]).isCloseTo(0.680, within(1e-4));
        assertThat(front.fold()).isEmpty();
        assertThat(front.grain()).isPresent();
        for (Piece piece : p.pieces()) assertThat(piece.outline().isCounterClockwise()).isTrue();
        // the mirrored sleeve is the sleeve's mirror image
        assertThat(p.pieces().get(3).outline().area()).isCloseTo(p.pieces().get(2).outline().area(), within(1e-9));
        assertThat(p.seams()).isEmpty();
        // laid out without overlap
        for (int i = 1; i < p.pieces().size(); i++) {
            Piece l = p.pieces().get(i - 1), r = p.pieces().get(i);
            assertThat(r.tx() + bounds(r.outline())[0]).isGreaterThan(l.tx() + bounds(l.outline())[2]);
        }
    }

    @Test
    void teaganMeshesWithinTheQualityBars() {
        Assumptions.assumeTrue(Files.exists(TEAGAN), "shared patterns absent");
        Pattern p = SvgPatternReader.read(TEAGAN);
        MeshInvariants.check(p, PatternMesher.mesh(p, 0.01));
    }

    @Test
    void teaganFoldedKeepsHalvesWithTheirFold() {
        Assumptions.assumeTrue(Files.exists(TEAGAN), "shared patterns absent");
        Pattern whole = SvgPatternReader.read(TEAGAN);
        Pattern half = SvgPatternReader.read(TEAGAN, new SvgPatternReader.Options(false, false));
        assertThat(half.pieces()).hasSize(3);
        Piece front = half.pieces().get(0);
        assertThat(front.fold()).get().satisfies(f -> {
            assertThat(f.x0()).isZero();
            assertThat(f.x1()).isZero();
        });
        assertThat(2 * front.outline().area()).isCloseTo(whole.pieces().get(0).outline().area(), within(1e-9));
    }

    @Test
    void unitsFromWidthAndViewBox() {
        String sq = "<path id=\"sq\" d=\"M1 1 H9 V9 H1 z\"/>";
        Pattern mm = svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100mm\" height=\"100mm\" viewBox=\"0 0 10 10\">" + sq + "</svg>");
        assertThat(mm.pieces().get(0).outline().area()).isCloseTo(0.08 * 0.08, within(1e-12));
        assertThat(mm.pieces().get(0).name()).isEqualTo("sq");
        Pattern cm = svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10cm\" height=\"10cm\" viewBox=\"0 0 10 10\">" + sq + "</svg>");
        assertThat(cm.pieces().get(0).outline().area()).isCloseTo(0.08 * 0.08, within(1e-12));
        Pattern in = svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1in\" height=\"1in\" viewBox=\"0 0 10 10\">" + sq + "</svg>");
        assertThat(in.pieces().get(0).outline().perimeter()).isCloseTo(4 * 0.8 * 0.0254, within(1e-12));
        // no size: user units are px at 96 dpi
        Pattern px = svg("<svg xmlns=\"http://www.w3.org/2000/svg\"><path d=\"M0 0 H96 V96 H0 z\"/></svg>");
        assertThat(px.pieces().get(0).outline().area()).isCloseTo(0.0254 * 0.0254, within(1e-12));
        assertThat(px.pieces().get(0).name()).isEqualTo("path 1");
    }

    @Test
    void groupTransformsApplyAndYPointsUp() {
        Pattern p = svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1000mm\" height=\"1000mm\" viewBox=\"0 0 1000 1000\">"
                + "<g transform=\"translate(100,200) scale(2)\"><path d=\"M0 0 h10 v10 h-10 z\" transform=\"rotate(90)\"/></g></svg>");
        Piece piece = p.pieces().get(0);
        assertThat(piece.outline().area()).isCloseTo(0.02 * 0.02, within(1e-12));
        // rotated square spans x -20..0, y 0..20 mm inside the group: centre (90, 210) mm on the page, y down
        assertThat(piece.tx()).isCloseTo(0.090, within(1e-9));
        assertThat(piece.ty()).isCloseTo(-0.210, within(1e-9));
    }

    @Test
    void arcsRelativeAndSmoothCommands() {
        Pattern disc = svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"2000mm\" height=\"2000mm\" viewBox=\"-1000 -1000 2000 2000\">"
                + "<path d=\"M -100 0 A 100 100 0 0 1 100 0 a 100 100 0 0 1 -200 0 Z\"/></svg>");
        assertThat(disc.pieces().get(0).outline().area()).isCloseTo(Math.PI * 0.01, within(0.01 * 1e-3 * Math.PI));
        // s and t reflect the previous control point: a symmetric blob, area positive and finite
        Pattern smooth = svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\">"
                + "<path d=\"m 10 50 c 0 -20 20 -40 40 -40 s 40 20 40 40 q 0 40 -40 40 t -40 -40 z\"/></svg>");
        Outline o = smooth.pieces().get(0).outline();
        assertThat(o.size()).isEqualTo(4);
        double[] b = bounds(o);
        assertThat(b[2] - b[0]).isCloseTo(0.08, within(1e-6));
        assertThat(o.edge(1).c1x() - o.edge(0).x1()).isCloseTo(o.edge(0).x1() - o.edge(0).c2x(), within(1e-9));
    }

    @Test
    void everyClosedSubpathIsAPieceAndOpenOnesAreNot() {
        Pattern p = svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\">"
                + "<defs><path id=\"hidden\" d=\"M0 0 H5 V5 z\"/></defs>"
                + "<path id=\"two\" d=\"M0 0 H10 V10 H0 Z M20 0 H30 V10 Z M40 0 H50\"/><path id=\"open\" d=\"M0 50 H50 V60\"/></svg>");
        assertThat(p.pieces()).extracting(Piece::name).containsExactly("two #1", "two #2");
    }

    @Test
    void polygonsAndRectsArePiecesToo() {
        Pattern p = svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\">"
                + "<polygon id=\"tri\" points=\"0,0 40,0 0,30\"/><rect id=\"r\" x=\"50\" y=\"10\" width=\"20\" height=\"30\"/></svg>");
        assertThat(p.pieces()).extracting(Piece::name).containsExactly("tri", "r");
        assertThat(p.pieces().get(0).outline().area()).isCloseTo(0.5 * 0.04 * 0.03, within(1e-12));
        assertThat(p.pieces().get(1).outline().area()).isCloseTo(0.02 * 0.03, within(1e-12));
        String head = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\">";
        assertThatThrownBy(() -> svg(head + "<rect id=\"r\" width=\"-2\" height=\"3\"/></svg>"))
                .hasMessage("t.svg: <rect id=\"r\">: rect needs a positive width and height");
        assertThatThrownBy(() -> svg(head + "<rect id=\"r\" x=\"1cm\" width=\"2\" height=\"3\"/></svg>"))
                .hasMessage("t.svg: <rect id=\"r\">: x must be a number in user units, got \"1cm\"");
        assertThatThrownBy(() -> svg(head + "<polygon id=\"q\" points=\"0,0 1,x\"/></svg>"))
                .hasMessageStartingWith("t.svg: <polygon id=\"q\">: bad points");
    }

    @Test
    void badFilesNameTheElementAndTheReason() {
        String head = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\">";
        assertThatThrownBy(() -> svg("<svg><path d=\"M0 0\"")).isInstanceOf(BadInputException.class)
                .hasMessageStartingWith("t.svg:1: not well-formed XML");
        assertThatThrownBy(() -> svg("<html/>")).hasMessage("t.svg: root element is <html>, not <svg>");
        assertThatThrownBy(() -> svg(head + "<path id=\"p1\" d=\"M 0 0 L 10 x\"/></svg>"))
                .isInstanceOf(BadInputException.class).hasMessageStartingWith("t.svg: <path id=\"p1\">: bad path data");
        assertThatThrownBy(() -> svg(head + "<path id=\"bow\" d=\"M0 0 L10 10 L10 0 L0 10 z\"/></svg>"))
                .hasMessageStartingWith("t.svg: <path id=\"bow\">: outline crosses itself");
        assertThatThrownBy(() -> svg(head + "<path d=\"M0 0 L10 10\"/></svg>")).hasMessage("t.svg: no closed path");
        assertThatThrownBy(() -> svg("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 a b\"><path d=\"M0 0 H1 V1 z\"/></svg>"))
                .hasMessageStartingWith("t.svg: <svg viewBox>: needs four numbers");
        assertThatThrownBy(() -> svg(head + "<g id=\"g1\" transform=\"translate(1,\"><path d=\"M0 0 H1 V1 z\"/></g></svg>"))
                .hasMessageStartingWith("t.svg: <g id=\"g1\">: bad transform");
        assertThatThrownBy(() -> svg("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"3em\"><path d=\"M0 0 H1 V1 z\"/></svg>"))
                .hasMessageStartingWith("t.svg: <svg width>: font-relative length");
    }

    @Test
    void freesewingPartCutOnFoldWithoutAFoldEdgeIsBadInput() {
        String fs = "<svg xmlns=\"http://www.w3.org/2000/svg\" freesewing=\"4\" width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\">"
                + "<g id=\"fs-stack-x.front-part-x.front\"><path class=\"fabric\" id=\"f\" d=\"M 10,0 L 50,0 L 50,50 L 10,50 z\"/>"
                + "<path class=\"fabric sa\" d=\"M 0,0 L 60,0 L 60,60 z\"/>"
                + "<path class=\"note\" marker-start=\"url(#cutonfoldFrom)\" d=\"M 0,5 L 5,5 L 5,45 L 0,45\"/></g></svg>";
        assertThatThrownBy(() -> svg(fs)).isInstanceOf(BadInputException.class)
                .hasMessage("t.svg: <path id=\"f\">: part 'x.front' is cut on the fold but no straight edge lies on the fold line x = 0");
        // with the edge on x = 0 it unfolds to twice the half, and the sa path is skipped
        Pattern ok = svg(fs.replace("M 10,0 L 50,0 L 50,50 L 10,50 z", "M 0,0 L 50,0 L 50,50 L 0,50 z"));
        assertThat(ok.pieces()).hasSize(1);
        assertThat(ok.pieces().get(0).outline().area()).isCloseTo(0.1 * 0.05, within(1e-12));
    }
}
