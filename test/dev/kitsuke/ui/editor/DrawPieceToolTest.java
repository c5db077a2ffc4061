package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import java.awt.event.KeyEvent;
import java.util.List;
import org.junit.jupiter.api.Test;

class DrawPieceToolTest {
    private static double[] layoutVertex(Piece pc, int i) {
        return pc.toLayout(pc.outline().vertexX(i), pc.outline().vertexY(i), new double[2]);
    }

    @Test
    void clicksMakeAPolygonClosedByEnterRunningCounterClockwise() {
        FakeEditor ed = new FakeEditor(new Pattern(List.of()));
        DrawPieceTool t = new DrawPieceTool(ed);
        // drawn clockwise: the tool turns it around
        double[][] pts = {{0, 0}, {0, 0.3}, {0.2, 0.3}, {0.2, 0}};
        for (double[] p : pts) ed.click(t, p[0], p[1]);
        assertThat(t.pointCount()).isEqualTo(4);
        assertThat(t.keyPressed(KeyEvent.VK_ENTER)).isTrue();
        Pattern p = ed.current();
        assertThat(p.pieces()).hasSize(1);
        Piece pc = p.pieces().get(0);
        assertThat(pc.name()).isEqualTo("piece 1");
        assertThat(pc.outline().size()).isEqualTo(4);
        assertThat(pc.outline().isCounterClockwise()).isTrue();
        assertThat(pc.outline().area()).isCloseTo(0.06, within(1e-12));
        assertThat(pc.tx()).isCloseTo(0.1, within(1e-12));
        assertThat(pc.ty()).isCloseTo(0.15, within(1e-12));
        for (int i = 0; i < 4; i++) {
            double[] q = layoutVertex(pc, i);
            assertThat(List.of(pts)).anySatisfy(e -> assertThat(Math.hypot(e[0] - q[0], e[1] - q[1])).isLessThan(1e-12));
        }
        assertThat(ed.selection()).isEqualTo(Selection.ofPiece(0));
        assertThat(t.pointCount()).isZero();
        assertThat(ed.undo.canUndo()).isTrue();
    }

    @Test
    void clickingTheFirstPointClosesAndDraggingPullsCurveHandles() {
        FakeEditor ed = new FakeEditor(new Pattern(List.of()));
        DrawPieceTool t = new DrawPieceTool(ed);
        ed.click(t, 0, 0);
        ed.click(t, 0.2, 0);
        // press at the top and drag along the way on (to the left): a smooth point with handles on both sides
        ed.press(t, 0.1, 0.2);
        ed.drag(t, 0.05, 0.2);
        ed.release(t, 0.05, 0.2);
        assertThat(ed.current().pieces()).isEmpty();
        ed.click(t, 0.0005, 0.0003);
        Piece pc = ed.current().pieces().get(0);
        assertThat(pc.outline().size()).isEqualTo(3);
        long curves = pc.outline().edges().stream().filter(e -> e.isCubic()).count();
        assertThat(curves).isEqualTo(2);
        // the curve through the top point bulges: the area exceeds the triangle's 0.02 m^2
        assertThat(pc.outline().area()).isGreaterThan(0.02);
    }

    @Test
    void aSelfCrossingOutlineIsRefusedAndStaysOpenForCorrection() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        ed.snapper().setEnabled(false);
        DrawPieceTool t = new DrawPieceTool(ed);
        double[][] bowtie = {{0, 0.5}, {0.2, 0.8}, {0.2, 0.5}, {0, 0.8}};
        for (double[] p : bowtie) ed.click(t, p[0], p[1]);
        assertThat(t.finish()).isFalse();
        // where the editor's rulers put it (the middle of the bow tie), in their centimetres
        assertThat(ed.lastRefusal()).isEqualTo("Piece refused: crosses itself at (10.0, 65.0) cm; move or remove points (Backspace)");
        assertThat(ed.current()).isEqualTo(Fixtures.twoRects());
        assertThat(t.pointCount()).isEqualTo(4);
        // Backspace drops the last point; the remaining triangle closes fine
        assertThat(t.keyPressed(KeyEvent.VK_BACK_SPACE)).isTrue();
        assertThat(t.finish()).isTrue();
        assertThat(ed.current().pieces()).hasSize(3);
        assertThat(ed.current().pieces().get(2).name()).isEqualTo("piece 3");
    }

    @Test
    void escapeAbandonsAndPointsSnapToTheGridAndToOtherPieces() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        DrawPieceTool t = new DrawPieceTool(ed);
        ed.click(t, 0.5, 0.5);
        assertThat(t.cancel()).isTrue();
        assertThat(t.pointCount()).isZero();
        assertThat(t.cancel()).isFalse();
        // 3 mm from the corner of "front" (0.2, 0.3): snaps onto it; 4 mm off the grid: snaps to 1 cm lines
        ed.click(t, 0.203, 0.302);
        ed.click(t, 0.204, 0.496);
        ed.click(t, 0.0, 0.5);
        assertThat(t.finish()).isTrue();
        Piece pc = ed.current().pieces().get(2);
        List<double[]> vs = List.of(layoutVertex(pc, 0), layoutVertex(pc, 1), layoutVertex(pc, 2));
        assertThat(vs).anySatisfy(q -> assertThat(Math.hypot(q[0] - 0.2, q[1] - 0.3)).isLessThan(1e-12));
        assertThat(vs).anySatisfy(q -> assertThat(Math.hypot(q[0] - 0.2, q[1] - 0.5)).isLessThan(1e-12));
    }

    @Test
    void fewerThanThreePointsAreRefused() {
        FakeEditor ed = new FakeEditor(new Pattern(List.of()));
        DrawPieceTool t = new DrawPieceTool(ed);
        ed.click(t, 0, 0);
        ed.click(t, 0.1, 0);
        assertThat(t.finish()).isFalse();
        assertThat(ed.lastRefusal()).isEqualTo("A piece needs at least 3 points");
        assertThat(ed.current().pieces()).isEmpty();
    }
}
