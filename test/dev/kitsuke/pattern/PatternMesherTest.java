package dev.kitsuke.pattern;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.mesh.MeshTopology;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

class PatternMesherTest {
    @ParameterizedTest
    @ValueSource(doubles = {0.01, 0.015, 0.02})
    void defaultTshirtMeetsTheQualityBars(double s) {
        Pattern p = DefaultPatterns.tshirt();
        MeshInvariants.check(p, PatternMesher.mesh(p, s));
    }

    @Test
    void defaultTshirtWeldsIntoOneGarmentWithFourOpenings() {
        Pattern p = DefaultPatterns.tshirt();
        PatternMesh m = PatternMesher.mesh(p, 0.01);
        MeshTopology topo = new MeshTopology(m.toLayoutMesh());
        int[] comp = new int[m.triangleCount()];
        assertThat(topo.triangleComponents(comp)).isEqualTo(1);
        // hem, neckline, two sleeve hems
        assertThat(topo.boundaryLoops(m.toLayoutMesh())).hasSize(4);
    }

    @Test
    void flippedPieceWindsTheOtherWay() {
        Piece sq = new Piece("sq", Outline.polygon(0, 0, 0.3, 0, 0.3, 0.2, 0, 0.2));
        PatternMesh a = PatternMesher.mesh(sq, 0.02), b = PatternMesher.mesh(sq.withFlipped(true), 0.02);
        assertThat(a.triangleCount()).isEqualTo(b.triangleCount());
        for (int f = 0; f < a.triangleCount(); f++) {
            assertThat(a.restSignedArea(f)).isPositive();
            assertThat(b.restSignedArea(f)).isNegative();
        }
        MeshInvariants.check(new Pattern(List.of(sq.withFlipped(true))), b);
    }

    @Test
    void deterministic() {
        Pattern p = DefaultPatterns.tshirt();
        PatternMesh a = PatternMesher.mesh(p, 0.015), b = PatternMesher.mesh(p, 0.015);
        assertThat(b.tri()).isEqualTo(a.tri());
        assertThat(b.cornerUv()).isEqualTo(a.cornerUv());
        assertThat(b.layoutPos()).isEqualTo(a.layoutPos());
    }

    @Test
    void seamSidesGetTheSameCountAndWeld() {
        // two squares of different size sewn edge to edge: the weld joins them into one strip
        Piece a = new Piece("a", Outline.polygon(0, 0, 0.2, 0, 0.2, 0.2, 0, 0.2));
        Piece b = new Piece("b", Outline.polygon(0, 0, 0.2, 0, 0.2, 0.23, 0, 0.23)).withLayout(0.3, 0, 0);
        // a's right edge (1, upward) to b's left edge (3, downward): the bottoms meet, so reversed
        Pattern p = new Pattern(List.of(a, b), List.of(Seam.of(0, 1, 1, 3, true)), List.of());
        PatternMesh m = PatternMesher.mesh(p, 0.02);
        // ceil(0.23 / 0.02) = 12 segments on both sides: 13 shared vertices
        assertThat(m.pieceVertexCount(0) + m.pieceVertexCount(1) - m.vertexCount()).isEqualTo(13);
        MeshInvariants.check(p, m);
    }

    @Test
    void twistedSeamIsSeenByTheWindingCheck() {
        Piece a = new Piece("a", Outline.polygon(0, 0, 0.2, 0, 0.2, 0.2, 0, 0.2));
        Piece b = a.withName("b");
        // both counter-clockwise: edge 1 of a and edge 3 of b must meet reversed; sewing them straight twists
        Pattern twisted = new Pattern(List.of(a, b), List.of(Seam.of(0, 1, 1, 3, false)), List.of());
        PatternMesh m = PatternMesher.mesh(twisted, 0.02);
        assertThatThrownBy(() -> MeshInvariants.check(twisted, m)).isInstanceOf(AssertionError.class);
    }

    @Test
    void spansOnOneEdge() {
        // a long edge sewn in two halves to two short edges
        Piece big = new Piece("big", Outline.polygon(0, 0, 0.4, 0, 0.4, 0.2, 0, 0.2));
        Piece l = new Piece("l", Outline.polygon(0, -0.2, 0.2, -0.2, 0.2, 0, 0, 0));
        Piece r = new Piece("r", Outline.polygon(0.2, -0.2, 0.4, -0.2, 0.4, 0, 0.2, 0));
        Pattern p = new Pattern(List.of(big, l, r), List.of(
                new Seam(0, 0, 0, 0.5, 1, 2, 0, 1, true), new Seam(0, 0, 0.5, 1, 2, 2, 0, 1, true)), List.of());
        PatternMesh m = PatternMesher.mesh(p, 0.02);
        MeshInvariants.check(p, m);
        int[] comp = new int[m.triangleCount()];
        assertThat(new MeshTopology(m.toLayoutMesh()).triangleComponents(comp)).isEqualTo(1);
    }

    @Test
    void overlappingSeamsAreBadInput() {
        Piece big = new Piece("big", Outline.polygon(0, 0, 0.4, 0, 0.4, 0.2, 0, 0.2));
        Pattern p = new Pattern(List.of(big, big.withName("other")), List.of(
                new Seam(0, 0, 0, 0.6, 1, 2, 0, 1, true), new Seam(0, 0, 0.4, 1, 1, 0, 0, 1, true)), List.of());
        assertThatThrownBy(() -> PatternMesher.mesh(p, 0.02)).isInstanceOf(BadInputException.class)
                .hasMessageContaining("seam").hasMessageContaining("piece 'big'");
    }

    @Test
    void badEdgeLengthAndInvalidOutlineAreBadInput() {
        Pattern p = DefaultPatterns.tshirt();
        assertThatThrownBy(() -> PatternMesher.mesh(p, 0)).isInstanceOf(BadInputException.class).hasMessageStartingWith("edge length");
        assertThatThrownBy(() -> PatternMesher.mesh(p, Double.NaN)).isInstanceOf(BadInputException.class);
        Piece bow = new Piece("bow", Outline.polygon(0, 0, 1, 1, 1, 0, 0, 1));
        assertThatThrownBy(() -> PatternMesher.mesh(bow, 0.05)).isInstanceOf(BadInputException.class)
                .hasMessageStartingWith("piece 'bow': outline crosses itself");
    }

    @Test
    void curvedPieceAreaMatches() {
        // a disc from four cubic quarters: area within 0.1% of the exact Bezier area
        double k = 0.5522847498 * 0.15;
        double r = 0.15;
        Outline disc = new Outline(List.of(
                Edge.cubic(r, 0, r, k, k, r, 0, r), Edge.cubic(0, r, -k, r, -r, k, -r, 0),
                Edge.cubic(-r, 0, -r, -k, -k, -r, 0, -r), Edge.cubic(0, -r, k, -r, r, -k, r, 0)));
        Pattern p = new Pattern(List.of(new Piece("disc", disc)));
        MeshInvariants.check(p, PatternMesher.mesh(p, 0.01));
    }

    @Test
    void dartSewnShutWeldsIntoAConeWithoutCollapsedTriangles() {
        // a 40 x 30 cm piece with a V dart cut into its top edge, the dart legs sewn together
        Piece p = new Piece("dart", Outline.polygon(0, 0, 0.4, 0, 0.4, 0.3, 0.23, 0.3, 0.2, 0.15, 0.17, 0.3, 0, 0.3));
        // edge 3 runs into the dart tip, edge 4 out of it: the mouths meet, so reversed
        Pattern pattern = new Pattern(List.of(p), List.of(Seam.of(0, 3, 0, 4, true)), List.of());
        PatternMesh m = PatternMesher.mesh(pattern, 0.01);
        int[] t = m.tri();
        for (int f = 0; f < m.triangleCount(); f++) {
            assertThat(t[3 * f]).isNotEqualTo(t[3 * f + 1]);
            assertThat(t[3 * f + 1]).isNotEqualTo(t[3 * f + 2]);
            assertThat(t[3 * f]).isNotEqualTo(t[3 * f + 2]);
        }
        MeshTopology topo = new MeshTopology(m.toLayoutMesh());
        assertThat(topo.nonManifoldEdges).isZero();
        // one opening left: the outline less the dart
        assertThat(topo.boundaryLoops(m.toLayoutMesh())).hasSize(1);
        assertThat(Math.abs(m.restArea(0) - p.outline().area()) / p.outline().area()).isLessThan(0.002);
    }

    @Test
    void randomStarPiecesMeshWithoutGapsOrOverlaps() {
        java.util.Random r = new java.util.Random(7);
        for (int k = 0; k < 150; k++) {
            int n = 5 + r.nextInt(8);
            double[] xy = new double[2 * n];
            for (int i = 0; i < n; i++) {
                double a = 2 * Math.PI * (i + 0.3 * r.nextDouble()) / n, rad = 0.1 + 0.3 * r.nextDouble();
                xy[2 * i] = rad * Math.cos(a);
                xy[2 * i + 1] = rad * Math.sin(a);
            }
            Piece p = new Piece("star " + k, Outline.polygon(xy));
            double s = 0.01 + 0.02 * r.nextDouble();
            PatternMesh m = PatternMesher.mesh(p, s);
            double area = p.outline().area();
            assertThat(Math.abs(m.restArea(0) - area) / area).as("area error of star %d", k).isLessThan(1e-3);
            for (int f = 0; f < m.triangleCount(); f++) assertThat(m.restSignedArea(f)).isPositive();
            assertThat(new MeshTopology(m.toLayoutMesh()).nonManifoldEdges).isZero();
            assertThat(new MeshTopology(m.toLayoutMesh()).boundaryLoops(m.toLayoutMesh())).hasSize(1);
        }
    }
}
