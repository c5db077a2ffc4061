package dev.kitsuke.pattern.io;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Pattern;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

/** The importers' maps from file coordinates to piece frames take a file's vertices onto the pieces' outline vertices. */
class ImportedPatternTest {
    private static final Path SHARED = Path.of(System.getProperty("user.dir")).resolve("../shared/patterns");

    /** Distance (metres) from a piece-frame point to the nearest outline vertex of a piece. */
    private static double toNearestVertex(ImportedPattern p, int piece, double fileX, double fileY) {
        double[] xy = p.toPiece(piece, fileX, fileY, new double[2]);
        Outline o = p.pattern().pieces().get(piece).outline();
        double best = Double.MAX_VALUE;
        for (int i = 0; i < o.size(); i++) best = Math.min(best, Math.hypot(o.vertexX(i) - xy[0], o.vertexY(i) - xy[1]));
        return best;
    }

    @Test
    void plainSvgDocumentUnitsMapOntoTheOutlineThroughViewBoxAndGroupTransforms() {
        // 2 user units per mm, a group moved by (10, 5) user units
        String svg = "<svg xmlns='http://www.w3.org/2000/svg' width='100mm' height='50mm' viewBox='0 0 200 100'>"
                + "<g transform='translate(10,5)'><path id='sq' d='M 0 0 L 40 0 L 40 20 L 0 20 Z'/></g></svg>";
        ImportedPattern p = SvgPatternReader.readImported(svg.getBytes(StandardCharsets.UTF_8), "t.svg", SvgPatternReader.Options.DEFAULT);
        assertThat(p.source(0)).isEqualTo("sq");
        for (double[] v : new double[][] {{10, 5}, {50, 5}, {50, 25}, {10, 25}}) {
            assertThat(toNearestVertex(p, 0, v[0], v[1])).as("vertex %s", v).isLessThan(1e-9);
        }
        // 40 user units across is 20 mm; y turns up
        double[] a = p.toPiece(0, 10, 5, new double[2]), b = p.toPiece(0, 50, 25, new double[2]);
        assertThat(b[0] - a[0]).isCloseTo(0.020, org.assertj.core.data.Offset.offset(1e-12));
        assertThat(b[1] - a[1]).isCloseTo(-0.010, org.assertj.core.data.Offset.offset(1e-12));
        double[] back = p.toFile(0, a[0], a[1], new double[2]);
        assertThat(back[0]).isCloseTo(10, org.assertj.core.data.Offset.offset(1e-9));
        assertThat(back[1]).isCloseTo(5, org.assertj.core.data.Offset.offset(1e-9));
    }

    @Test
    void freeSewingVerticesMapOntoTheirPartsIncludingTheMirroredCopy() {
        Path file = SHARED.resolve("freesewing-teagan-tshirt.svg");
        Assumptions.assumeTrue(Files.isRegularFile(file), "no ../shared");
        ImportedPattern p = PatternFiles.readImported(file, true);
        Pattern pat = p.pattern();
        int front = pat.indexOf("teagan.front"), sleeve = pat.indexOf("teagan.sleeve"), mirrored = pat.indexOf("teagan.sleeve mirrored");
        assertThat(front).isNotNegative();
        assertThat(mirrored).isNotNegative();
        // path vertex + the stack's translate, in document user units (mm)
        assertThat(toNearestVertex(p, front, 122.92 + 2.000000000000009, 10.1 + 1.643217286108948)).isLessThan(1e-6);
        assertThat(toNearestVertex(p, front, 247.8 + 2.000000000000009, 690 + 1.643217286108948)).isLessThan(1e-6);
        assertThat(p.source(front)).isEqualTo("fs-1");
        double sx = 204.55 + 804.041838611078, sy = 61.36 + 166.6499861264868;
        assertThat(toNearestVertex(p, sleeve, sx, sy)).isLessThan(1e-6);
        assertThat(toNearestVertex(p, mirrored, sx, sy)).isLessThan(1e-6);
        double[] a = p.toPiece(sleeve, sx, sy, new double[2]), b = p.toPiece(mirrored, sx, sy, new double[2]);
        assertThat(b[0]).isCloseTo(-a[0], org.assertj.core.data.Offset.offset(1e-12));
    }

    @Test
    void garmentCodePanelVerticesInCentimetresMapOntoTheirPieces() {
        Path file = SHARED.resolve("garmentcode-shirt_specification.json");
        Assumptions.assumeTrue(Files.isRegularFile(file), "no ../shared");
        ImportedPattern p = PatternFiles.readImported(file, true);
        int i = p.pattern().indexOf("left_ftorso");
        assertThat(p.source(i)).isEqualTo("left_ftorso");
        assertThat(toNearestVertex(p, i, 17.2284, 44.244515089188226)).isLessThan(1e-9);
        assertThat(p.toPiece(i, 28.690530000000003, 0, new double[2])[0]).isCloseTo(0.2869053, org.assertj.core.data.Offset.offset(1e-12));
    }
}
