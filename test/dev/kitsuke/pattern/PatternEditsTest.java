package dev.kitsuke.pattern;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;

class PatternEditsTest {
    /** Two 20 x 30 cm rectangles side by side, the right side of A sewn to the left side of B. */
    private static Pattern twoPanels() {
        Piece a = new Piece("front", Outline.polygon(0, 0, 0.2, 0, 0.2, 0.3, 0, 0.3));
        Piece b = new Piece("back", Outline.polygon(0, 0, 0.2, 0, 0.2, 0.3, 0, 0.3)).withLayout(0.3, 0, 0);
        return new Pattern(List.of(a, b), List.of(Seam.of(0, 1, 1, 3, true)), List.of(new Stroke2D(0, new float[] {0.05f, 0.1f, 0.15f, 0.1f}, 1)));
    }

    /** The layout points of a seam's two sides at fraction u of the A span (B runs backwards when reversed). */
    private static double[][] matched(Pattern p, Seam s, double u) {
        double fb = s.reversed() ? 1 - u : u;
        return new double[][] {
            sidePoint(p, s.pieceA(), s.edgeA(), s.a0() + u * (s.a1() - s.a0())),
            sidePoint(p, s.pieceB(), s.edgeB(), s.b0() + fb * (s.b1() - s.b0()))};
    }

    private static double[] sidePoint(Pattern p, int piece, int edge, double f) {
        Piece pc = p.pieces().get(piece);
        Edge e = pc.outline().edge(edge);
        double[] q = e.point(e.parameterAt(f), new double[2]);
        return pc.toLayout(q[0], q[1], q);
    }

    /** Every point matched by the seams of {@code after} is matched the same way by some seam of {@code before}. */
    private static void assertSameMatching(Pattern before, Pattern after) {
        for (Seam s : after.seams()) {
            for (double u = 0; u <= 1.0001; u += 0.25) {
                double[][] m = matched(after, s, u);
                boolean found = false;
                for (Seam o : before.seams()) {
                    for (double v = 0; v <= 1.0001 && !found; v += 1.0 / 2048) {
                        double[][] n = matched(before, o, v);
                        found = dist(m[0], n[0]) < 1e-3 && dist(m[1], n[1]) < 1e-3;
                    }
                }
                assertThat(found).as("seam %s at %s matches as before", s, u).isTrue();
            }
        }
    }

    private static double dist(double[] a, double[] b) {
        return Math.hypot(a[0] - b[0], a[1] - b[1]);
    }

    @Test
    void insertingOnAnUnsewnEdgeShiftsLaterSeamEdges() {
        Pattern p = PatternEdits.insertVertex(twoPanels(), 1, 0, 0.5);
        assertThat(p.pieces().get(1).outline().size()).isEqualTo(5);
        assertThat(p.seams()).containsExactly(Seam.of(0, 1, 1, 4, true));
        assertSameMatching(twoPanels(), p);
    }

    @Test
    void insertingOnASewnEdgeSplitsTheSeamAndKeepsTheMatching() {
        Pattern before = twoPanels();
        Pattern p = PatternEdits.insertVertex(before, 0, 1, 0.25);
        assertThat(p.seams()).hasSize(2);
        assertThat(p.seams()).extracting(Seam::edgeA).containsExactly(1, 2);
        assertThat(p.seams().get(0).b0()).isCloseTo(0.75, within(1e-9));
        assertThat(p.seams().get(0).lengthA(p)).isCloseTo(p.seams().get(0).lengthB(p), within(1e-9));
        assertSameMatching(before, p);
        // split the other side too, at a point that does not line up with the first split
        Pattern q = PatternEdits.insertVertex(p, 1, 3, 0.6);
        assertThat(q.seams()).hasSize(3);
        for (Seam s : q.seams()) assertThat(s.mismatch(q)).isLessThan(1e-9);
        assertSameMatching(before, q);
    }

    @Test
    void removingAPointMergesEdgesAndKeepsSeamsInPlace() {
        Pattern before = twoPanels();
        Pattern split = PatternEdits.insertVertex(before, 0, 1, 0.5);
        Pattern merged = PatternEdits.removeVertex(split, 0, 2);
        assertThat(merged.pieces().get(0).outline()).isEqualTo(before.pieces().get(0).outline());
        assertThat(merged.seams()).hasSize(2).allSatisfy(s -> assertThat(s.edgeA()).isEqualTo(1));
        assertSameMatching(before, merged);
        // removing vertex 0 merges the last edge (sewn, 30 cm) and the first (10 cm) into edge 3
        Pattern r0 = PatternEdits.removeVertex(PatternEdits.insertVertex(before, 1, 0, 0.5), 1, 0);
        assertThat(r0.seams()).extracting(Seam::edgeB).containsExactly(3);
        assertThat(r0.seams().get(0).b1()).isCloseTo(0.75, within(1e-12));
        assertThat(sidePoint(r0, 1, 3, 0)).containsExactly(new double[] {0.3, 0.3}, within(1e-12));
    }

    @Test
    void mirrorFlipsTheLayoutShapeAndKeepsDirectionSeamsAndStrokes() {
        Piece a = new Piece("front", Outline.polygon(0, 0, 0.2, 0, 0.1, 0.3));
        Piece rotated = a.withLayout(0.1, 0.05, 0.4);
        Pattern p = new Pattern(List.of(rotated, a.withLayout(0.5, 0, 0)), List.of(Seam.of(0, 1, 1, 2, true)),
                List.of(new Stroke2D(0, new float[] {0.05f, 0.02f, 0.15f, 0.02f}, 1)));
        Pattern m = PatternEdits.mirror(p, 0, true);
        Piece mp = m.pieces().get(0);
        assertThat(mp.outline().isCounterClockwise()).isTrue();
        assertThat(mp.outline().area()).isCloseTo(a.outline().area(), within(1e-12));
        // the layout vertices are the old ones mirrored across the vertical line through the old box centre
        double[] c = rotated.toLayout(0.1, 0.15, new double[2]);
        for (int i = 0; i < 3; i++) {
            double[] q = rotated.toLayout(a.outline().vertexX(i), a.outline().vertexY(i), new double[2]);
            double[] mirroredPoint = {2 * c[0] - q[0], q[1]};
            boolean found = false;
            for (int j = 0; j < 3; j++) {
                found |= dist(mp.toLayout(mp.outline().vertexX(j), mp.outline().vertexY(j), new double[2]), mirroredPoint) < 1e-9;
            }
            assertThat(found).as("vertex %d mirrored", i).isTrue();
        }
        assertThat(m.seams().get(0).edgeA()).isEqualTo(1);
        assertThat(m.seams().get(0).reversed()).isFalse();
        float[] s = m.strokes().get(0).points();
        assertThat(s[0]).isCloseTo(0.15f, within(1e-6f));
        // mirroring twice gives the piece back
        Pattern back = PatternEdits.mirror(m, 0, true);
        for (int i = 0; i < 3; i++) {
            double[] q0 = rotated.toLayout(a.outline().vertexX(i), a.outline().vertexY(i), new double[2]);
            Piece bp = back.pieces().get(0);
            double[] q1 = bp.toLayout(bp.outline().vertexX(i), bp.outline().vertexY(i), new double[2]);
            assertThat(dist(q0, q1)).isLessThan(1e-9);
        }
        assertThat(back.seams()).isEqualTo(p.seams());
    }

    @Test
    void mirrorTopBottom() {
        Piece a = new Piece("tri", Outline.polygon(0, 0, 0.2, 0, 0.0, 0.3));
        Piece mp = PatternEdits.mirror(new Pattern(List.of(a)), 0, false).pieces().get(0);
        double[][] expected = {{0, 0.3}, {0.2, 0.3}, {0, 0}};
        for (double[] e : expected) {
            boolean found = false;
            for (int j = 0; j < 3; j++) found |= dist(mp.toLayout(mp.outline().vertexX(j), mp.outline().vertexY(j), new double[2]), e) < 1e-9;
            assertThat(found).as("mirrored vertex (%s, %s)", e[0], e[1]).isTrue();
        }
        assertThat(mp.outline().isCounterClockwise()).isTrue();
    }

    @Test
    void scaleAboutTheBoxCentre() {
        Pattern p = PatternEdits.scale(twoPanels(), 0, 1.5);
        Piece a = p.pieces().get(0);
        assertThat(a.outline().area()).isCloseTo(0.06 * 2.25, within(1e-12));
        assertThat(PatternEdits.bounds(a.outline())).containsExactly(new double[] {-0.05, -0.075, 0.25, 0.375}, within(1e-12));
        assertThat(p.strokes().get(0).points()[0]).isCloseTo(0.025f, within(1e-6f));
        assertThat(p.seams()).isEqualTo(twoPanels().seams());
    }

    @Test
    void rotateAboutAPivotKeepsThePivot() {
        Pattern p = PatternEdits.rotate(twoPanels(), 1, Math.PI / 2, 0.4, 0.15);
        Piece b = p.pieces().get(1);
        double[] centre = b.toLayout(0.1, 0.15, new double[2]);
        assertThat(centre[0]).isCloseTo(0.4, within(1e-12));
        assertThat(centre[1]).isCloseTo(0.15, within(1e-12));
        assertThat(b.rotation()).isCloseTo(Math.PI / 2, within(1e-12));
    }

    @Test
    void duplicateTakesTheNextFreeName() {
        Pattern p = PatternEdits.duplicate(twoPanels(), 0, 0.02, 0.02);
        Pattern q = PatternEdits.duplicate(p, 2, 0.02, 0.02);
        assertThat(q.pieces()).extracting(Piece::name).containsExactly("front", "back", "front 2", "front 3");
        assertThat(q.pieces().get(3).tx()).isCloseTo(0.04, within(1e-12));
        assertThat(q.seams()).hasSize(1);
        assertThat(q.strokes()).hasSize(1);
    }
}
