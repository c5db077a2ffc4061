package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Stroke2D;
import org.junit.jupiter.api.Test;

class StrokeToolTest {
    @Test
    void strokesAreNumberedInDrawingOrderInTheirPiecesFrame() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        StrokeTool t = new StrokeTool(ed);
        ed.dragLine(t, 0.35, 0.1, 0.45, 0.1, 30);
        ed.dragLine(t, 0.05, 0.2, 0.15, 0.25, 30);
        ed.dragLine(t, 0.4, 0.05, 0.4, 0.25, 30);
        Pattern p = ed.current();
        assertThat(p.strokes()).extracting(Stroke2D::order).containsExactly(1, 2, 3);
        assertThat(p.strokes()).extracting(Stroke2D::piece).containsExactly(1, 0, 1);
        Stroke2D s = p.strokes().get(0);
        // the back is centred at (0.4, 0.15): its frame sees the stroke from (-0.05, -0.05) to (0.05, -0.05)
        assertThat(s.x(0)).isCloseTo(-0.05f, within(1e-6f));
        assertThat(s.y(0)).isCloseTo(-0.05f, within(1e-6f));
        assertThat(s.x(s.pointCount() - 1)).isCloseTo(0.05f, within(1e-6f));
        assertThat(s.length()).isCloseTo(0.1, within(1e-6));
        // points are at least 3 px (3 mm here) apart
        assertThat(s.pointCount()).isBetween(10, 31);
        assertThat(ed.selection()).isEqualTo(Selection.ofStroke(2));
    }

    @Test
    void deleteKeepsNumbersTheNextStrokeTakesTheGapAndRenumberClosesIt() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        StrokeTool t = new StrokeTool(ed);
        for (int i = 0; i < 3; i++) ed.dragLine(t, 0.05, 0.05 + 0.08 * i, 0.15, 0.05 + 0.08 * i, 20);
        ed.select(Selection.ofStroke(0));
        assertThat(EditCommands.deleteSelection(ed)).isTrue();
        assertThat(EditCommands.strokeNumbers(ed.current())).containsExactly(2, 3);
        assertThat(EditCommands.renumberStrokes(ed)).isTrue();
        assertThat(EditCommands.strokeNumbers(ed.current())).containsExactly(1, 2);
        // each pairs with the body stroke of its new number now: the line says which changed
        assertThat(ed.messages.get(ed.messages.size() - 1)).isEqualTo("Strokes renumbered: 2 \u2192 1, 3 \u2192 2 (each pairs with the body stroke of its new number)");
        assertThat(EditCommands.renumberStrokes(ed)).isFalse();
        ed.undo.undo();
        assertThat(EditCommands.strokeNumbers(ed.current())).containsExactly(2, 3);
        // the next stroke takes the number freed: a stroke drawn again pairs as the deleted one did
        assertThat(t.hint()).endsWith("stroke 1");
        ed.dragLine(t, 0.35, 0.1, 0.45, 0.1, 20);
        assertThat(EditCommands.strokeNumbers(ed.current())).containsExactly(2, 3, 1);
        ed.dragLine(t, 0.35, 0.2, 0.45, 0.2, 20);
        assertThat(EditCommands.strokeNumbers(ed.current())).containsExactly(2, 3, 1, 4);
    }

    @Test
    void strokesStartOnAPieceStayOnItAndAreLongEnough() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        StrokeTool t = new StrokeTool(ed);
        ed.dragLine(t, 0.25, 0.1, 0.28, 0.1, 10);
        assertThat(ed.lastRefusal()).isEqualTo("Start a stroke on a piece");
        ed.dragLine(t, 0.1, 0.1, 0.105, 0.1, 5);
        assertThat(ed.lastRefusal()).startsWith("Stroke too short");
        assertThat(ed.current().strokes()).isEmpty();
        // a stroke that leaves its piece keeps only the points on it
        ed.dragLine(t, 0.1, 0.1, 0.35, 0.1, 50);
        Stroke2D s = ed.current().strokes().get(0);
        assertThat(s.piece()).isZero();
        for (int i = 0; i < s.pointCount(); i++) assertThat(s.x(i)).isLessThanOrEqualTo(0.1f);
    }

    @Test
    void nGivesTheSelectedStrokeAnotherNumberAndTheOthersShift() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        StrokeTool t = new StrokeTool(ed);
        for (int i = 0; i < 3; i++) ed.dragLine(t, 0.05, 0.05 + 0.08 * i, 0.15, 0.05 + 0.08 * i, 20);
        float third = ed.current().strokes().get(2).y(0);
        ed.select(Selection.ofStroke(2));
        assertThat(EditCommands.setStrokeNumber(ed, " 1 ")).isTrue();
        // the third drawn is 1 now, the others moved up by one; the list runs by number
        assertThat(EditCommands.strokeNumbers(ed.current())).containsExactly(1, 2, 3);
        assertThat(ed.current().strokes().get(0).y(0)).isEqualTo(third);
        assertThat(ed.messages.get(ed.messages.size() - 1)).startsWith("Stroke 3 is now number 1");
        // out of range, not a number, or nothing selected: refused, nothing changes
        ed.select(Selection.ofStroke(0));
        assertThat(EditCommands.setStrokeNumber(ed, "4")).isFalse();
        assertThat(ed.lastRefusal()).isEqualTo("Stroke number must lie in 1..3, not 4");
        assertThat(EditCommands.setStrokeNumber(ed, "one")).isFalse();
        assertThat(ed.lastRefusal()).isEqualTo("Stroke number: 'one' is not a whole number");
        ed.select(Selection.NONE);
        assertThat(EditCommands.setStrokeNumber(ed, "2")).isFalse();
        assertThat(EditCommands.strokeNumbers(ed.current())).containsExactly(1, 2, 3);
        ed.undo.undo();
        assertThat(ed.current().strokes().get(2).y(0)).isEqualTo(third);
    }
}
