package dev.kitsuke.pattern;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.io.BadInputException;
import java.util.List;
import org.junit.jupiter.api.Test;

class PatternModelTest {
    private static Outline square(double s) {
        return Outline.polygon(0, 0, s, 0, s, s, 0, s);
    }

    @Test
    void outlineAreaPerimeterAndDirection() {
        Outline o = square(0.5);
        assertThat(o.area()).isCloseTo(0.25, within(1e-12));
        assertThat(o.perimeter()).isCloseTo(2.0, within(1e-12));
        assertThat(o.isCounterClockwise()).isTrue();
        assertThat(o.reversed().isCounterClockwise()).isFalse();
        assertThat(o.reversed().edge(0).x0()).isEqualTo(o.edge(3).x1());
    }

    @Test
    void outlineMustClose() {
        assertThatThrownBy(() -> new Outline(List.of(Edge.line(0, 0, 1, 0), Edge.line(1, 0, 1, 1))))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("edge 0");
    }

    @Test
    void vertexEditsKeepTheLoopClosed() {
        Outline o = square(1).withVertex(2, 2, 2);
        assertThat(o.edge(1).x1()).isEqualTo(2.0);
        assertThat(o.edge(2).x0()).isEqualTo(2.0);
        Outline ins = o.withVertexInserted(0, 0.5);
        assertThat(ins.size()).isEqualTo(5);
        assertThat(ins.vertexX(1)).isCloseTo(0.5, within(1e-12));
        assertThat(ins.area()).isCloseTo(o.area(), within(1e-12));
        assertThat(ins.withVertexRemoved(1)).isEqualTo(o);
    }

    @Test
    void validatorRejectsSelfIntersectionAndZeroArea() {
        Outline bowtie = Outline.polygon(0, 0, 1, 1, 1, 0, 0, 1);
        assertThat(OutlineValidator.problem(bowtie)).get().asString().contains("crosses itself");
        Outline flat = Outline.polygon(0, 0, 1, 0, 2, 0);
        assertThat(OutlineValidator.isValid(flat)).isFalse();
        assertThat(OutlineValidator.isValid(square(0.1))).isTrue();
        assertThatThrownBy(() -> OutlineValidator.require(bowtie, "piece 'front'"))
                .isInstanceOf(BadInputException.class).hasMessageStartingWith("piece 'front': outline crosses itself");
    }

    @Test
    void validatorRefusesAnOutlineTooLargeForAGarmentWithoutWalkingIt() {
        // a damaged coordinate: 10^7 m would be 10^10 steps of the millimetre walk
        Outline huge = Outline.polygon(0, 0, 1e7, 0, 1e7, 1, 0, 1);
        assertThat(OutlineValidator.problem(huge)).get().asString().contains("2.00e+07 m around, more than 100 m around");
        assertThat(OutlineValidator.problem(Outline.polygon(0, 0, 1e308, 0, 1e308, 1e308, 0, 1e308))).get().asString()
                .contains("outline is too large to measure");
        assertThat(OutlineValidator.isValid(square(20))).isTrue();
    }

    @Test
    void validatorSeesACurveCrossingAnEdge() {
        // a curve bulging out through the opposite side
        Outline o = new Outline(List.of(Edge.line(0, 0, 1, 0), Edge.line(1, 0, 1, 0.1),
                Edge.cubic(1, 0.1, 0.6, -1, 0.4, -1, 0, 0.1), Edge.line(0, 0.1, 0, 0)));
        assertThat(OutlineValidator.isValid(o)).isFalse();
    }

    @Test
    void seamLengthsAndMismatch() {
        Pattern p = new Pattern(List.of(new Piece("a", square(1)), new Piece("b", Outline.polygon(0, 0, 1.02, 0, 1.02, 1, 0, 1))),
                List.of(Seam.of(0, 0, 1, 0, true), new Seam(0, 1, 0, 0.5, 1, 1, 0.5, 1, false)), List.of());
        Seam s = p.seams().get(0);
        assertThat(s.lengthA(p)).isCloseTo(1.0, within(1e-12));
        assertThat(s.lengthB(p)).isCloseTo(1.02, within(1e-12));
        assertThat(s.mismatch(p)).isCloseTo(0.02 / 1.02, within(1e-12));
        assertThat(s.lengthsDiffer(p)).isTrue();
        Seam half = p.seams().get(1);
        assertThat(half.lengthA(p)).isCloseTo(0.5, within(1e-12));
        assertThat(half.lengthsDiffer(p)).isFalse();
    }

    @Test
    void patternChecksReferences() {
        List<Piece> one = List.of(new Piece("a", square(1)));
        assertThatThrownBy(() -> new Pattern(one, List.of(Seam.of(0, 0, 1, 0, true)), List.of()))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("missing piece 1");
        assertThatThrownBy(() -> new Pattern(one, List.of(Seam.of(0, 0, 0, 7, true)), List.of()))
                .hasMessageContaining("missing edge 7");
        assertThatThrownBy(() -> new Seam(0, 0, 0.5, 0.2, 0, 1, 0, 1, false)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void removingAPieceDropsAndReindexes() {
        Pattern p = new Pattern(List.of(new Piece("a", square(1)), new Piece("b", square(1)), new Piece("c", square(1))),
                List.of(Seam.of(0, 0, 1, 0, true), Seam.of(0, 1, 2, 1, true)), List.of());
        p = p.withStrokeAdded(2, new float[] {0, 0, 0.1f, 0.1f}).withStrokeAdded(1, new float[] {0, 0, 0.2f, 0});
        Pattern q = p.withPieceRemoved(1);
        assertThat(q.pieces()).extracting(Piece::name).containsExactly("a", "c");
        assertThat(q.seams()).containsExactly(Seam.of(0, 1, 1, 1, true));
        assertThat(q.strokes()).hasSize(1);
        assertThat(q.strokes().get(0).piece()).isEqualTo(1);
        assertThat(q.strokes().get(0).order()).isEqualTo(1);
        // p is unchanged: edits make new values
        assertThat(p.pieces()).hasSize(3);
    }

    @Test
    void strokesNumberInDrawingOrderAndRenumber() {
        Pattern p = new Pattern(List.of(new Piece("a", square(1))));
        p = p.withStrokeAdded(0, new float[] {0, 0, 0, 1}).withStrokeAdded(0, new float[] {0, 0, 1, 0})
                .withStrokeAdded(0, new float[] {0, 0, 1, 1});
        assertThat(p.strokes()).extracting(Stroke2D::order).containsExactly(1, 2, 3);
        Pattern q = p.withStrokeRemoved(0).withStrokesRenumbered();
        assertThat(q.strokes()).extracting(Stroke2D::order).containsExactly(1, 2);
        assertThat(q.strokes().get(0).x(1)).isEqualTo(1f);
    }

    @Test
    void layoutRoundTrip() {
        Piece p = new Piece("a", square(1)).withLayout(0.3, -0.2, 0.7);
        double[] l = p.toLayout(0.4, 0.9, new double[2]);
        double[] back = p.fromLayout(l[0], l[1], new double[2]);
        assertThat(back[0]).isCloseTo(0.4, within(1e-12));
        assertThat(back[1]).isCloseTo(0.9, within(1e-12));
        assertThat(p.withFlipped(true).flipped()).isTrue();
        assertThat(p.withFlipped(true).outline()).isEqualTo(p.outline());
    }

    @Test
    void placement3dRotatesAboutFixedAxes() {
        double[] d = new Placement3D(0, 0, 0, 0, 90, 0).apply(1, 0, new double[3]);
        assertThat(d[0]).isCloseTo(0, within(1e-12));
        assertThat(d[2]).isCloseTo(-1, within(1e-12));
        d = new Placement3D(1, 2, 3, 90, 0, 0).apply(0, 1, new double[3]);
        assertThat(d).containsExactly(new double[] {1, 2, 4}, within(1e-12));
    }
}
