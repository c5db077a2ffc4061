package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import java.awt.event.InputEvent;
import org.junit.jupiter.api.Test;

class PointToolTest {
    @Test
    void draggingAPointMovesItSnappedToTheGrid() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        PointTool t = new PointTool(ed);
        // front's top-right corner (0.2, 0.3) to about (0.224, 0.356): the 1 cm grid catches it
        ed.dragLine(t, 0.2, 0.3, 0.2238, 0.3562, 10);
        Piece pc = ed.current().pieces().get(0);
        double[] q = pc.toLayout(pc.outline().vertexX(2), pc.outline().vertexY(2), new double[2]);
        assertThat(q[0]).isCloseTo(0.22, within(1e-12));
        assertThat(q[1]).isCloseTo(0.36, within(1e-12));
        assertThat(ed.selection()).isEqualTo(Selection.ofPoint(0, 2));
        assertThat(ed.undo.getUndoPresentationName()).isEqualTo("Undo Move point");
    }

    @Test
    void aDragThatCrossesTheOutlineIsRefusedAndThePieceStaysAsItWas() {
        Pattern start = Fixtures.twoRects();
        FakeEditor ed = new FakeEditor(start);
        PointTool t = new PointTool(ed);
        // pull the top-right corner of the front down below its bottom edge: the outline crosses itself
        ed.press(t, 0.2, 0.3);
        ed.drag(t, 0.1, -0.1);
        assertThat(ed.preview()).isNotNull();
        assertThat(ed.lastRefusal()).startsWith("Invalid shape: outline crosses itself");
        ed.release(t, 0.1, -0.1);
        assertThat(ed.current()).isEqualTo(start);
        assertThat(ed.preview()).isNull();
        assertThat(ed.lastRefusal()).startsWith("Move point: piece 'front' outline crosses itself");
        assertThat(ed.undo.canUndo()).isFalse();
    }

    @Test
    void doubleClickInsertsAndAltClickRemovesAPointKeepingTheSeam() {
        Pattern start = Fixtures.twoRects().withSeamAdded(Seam.of(0, 1, 1, 3, true));
        FakeEditor ed = new FakeEditor(start);
        PointTool t = new PointTool(ed);
        // double-click the sewn right edge of the front at a third of its height
        ed.press(t, 0.2, 0.1, 0, 2);
        Pattern p = ed.current();
        assertThat(p.pieces().get(0).outline().size()).isEqualTo(5);
        assertThat(p.seams()).hasSize(2);
        assertThat(p.seams().get(0).lengthA(p) + p.seams().get(1).lengthA(p)).isCloseTo(0.3, within(1e-9));
        assertThat(ed.selection()).isEqualTo(Selection.ofPoint(0, 2));
        // Alt+click the new point: removed, the outline is the rectangle again
        ed.press(t, 0.2, 0.1, InputEvent.ALT_DOWN_MASK, 1);
        assertThat(ed.current().pieces().get(0).outline()).isEqualTo(start.pieces().get(0).outline());
        // a triangle keeps its three points
        ed.press(t, 0.2, 0.3, InputEvent.ALT_DOWN_MASK, 1);
        ed.press(t, 0.2, 0.0, InputEvent.ALT_DOWN_MASK, 1);
        assertThat(ed.current().pieces().get(0).outline().size()).isEqualTo(3);
        assertThat(EditCommands.removePoint(ed, 0, 0)).isFalse();
        assertThat(ed.lastRefusal()).isEqualTo("'front' keeps at least 3 points");
    }

    @Test
    void draggingACurveHandleReshapesTheCurve() {
        Pattern start = Fixtures.twoRects();
        FakeEditor ed = new FakeEditor(start);
        ed.snapper().setEnabled(false);
        PointTool t = new PointTool(ed);
        // make the front's top edge a curve by inserting nothing: replace it with a cubic and select the piece
        Piece pc = start.pieces().get(0);
        java.util.List<Edge> es = new java.util.ArrayList<>(pc.outline().edges());
        Edge top = es.get(2);
        es.set(2, Edge.cubic(top.x0(), top.y0(), 0.05, 0.15, -0.05, 0.15, top.x1(), top.y1()));
        ed.document.set(start.withPiece(0, pc.withOutline(new dev.kitsuke.pattern.Outline(es))));
        ed.select(Selection.ofPiece(0));
        double area0 = ed.current().pieces().get(0).outline().area();
        // the first handle sits at layout (0.15, 0.3); pull it up 10 cm
        ed.dragLine(t, 0.15, 0.3, 0.15, 0.4, 5);
        Edge e = ed.current().pieces().get(0).outline().edge(2);
        assertThat(e.c1y()).isCloseTo(0.25, within(1e-12));
        assertThat(e.c2y()).isCloseTo(0.15, within(1e-12));
        assertThat(ed.current().pieces().get(0).outline().area()).isGreaterThan(area0);
    }

    @Test
    void draggingAnEdgeOfTheSelectedPieceBendsItThroughTheCursor() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        ed.select(Selection.ofPiece(0));
        PointTool t = new PointTool(ed);
        // grab the middle of the front's top edge (0.1, 0.3) and pull it up 3 cm
        ed.dragLine(t, 0.1, 0.3, 0.1, 0.33, 6);
        Piece pc = ed.current().pieces().get(0);
        Edge top = pc.outline().edge(2);
        assertThat(top.isCubic()).isTrue();
        double[] mid = pc.toLayout(top.point(0.5, new double[2])[0], top.point(0.5, new double[2])[1], new double[2]);
        assertThat(mid[0]).isCloseTo(0.1, within(1e-9));
        assertThat(mid[1]).isCloseTo(0.33, within(1e-9));
        assertThat(pc.outline().area()).isGreaterThan(0.06);
        assertThat(ed.undo.getUndoPresentationName()).isEqualTo("Undo Bend edge");
        // off-centre: the grabbed point of the bottom edge, a quarter along, follows the cursor exactly
        ed.dragLine(t, 0.05, 0.0, 0.05, -0.02, 4);
        Piece pb = ed.current().pieces().get(0);
        double[] q = pb.outline().edge(0).point(0.25, new double[2]);
        pb.toLayout(q[0], q[1], q);
        assertThat(q[0]).isCloseTo(0.05, within(1e-9));
        assertThat(q[1]).isCloseTo(-0.02, within(1e-9));
    }
}
