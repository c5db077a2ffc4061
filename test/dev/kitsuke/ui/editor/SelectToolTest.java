package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Seam;
import java.awt.event.InputEvent;
import java.util.List;
import org.junit.jupiter.api.Test;

class SelectToolTest {
    @Test
    void dragAPieceToMoveItWithItsNearestCornerSnappingToAnotherPiece() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        SelectTool t = new SelectTool(ed);
        // grab the back near its bottom-left corner (0.3, 0) and drop that corner 4 mm from front's (0.2, 0)
        ed.dragLine(t, 0.305, 0.005, 0.209, 0.003, 10);
        assertThat(ed.current().pieces().get(1).tx()).isCloseTo(0.3, within(1e-12));
        assertThat(ed.current().pieces().get(1).ty()).isCloseTo(0.15, within(1e-12));
        assertThat(ed.selection()).isEqualTo(Selection.ofPiece(1));
        assertThat(ed.undo.getUndoPresentationName()).isEqualTo("Undo Move piece");
        // without snapping the move is exact
        ed.snapper().setEnabled(false);
        ed.dragLine(t, 0.25, 0.1, 0.2537, 0.1, 3);
        assertThat(ed.current().pieces().get(1).tx()).isCloseTo(0.3037, within(1e-12));
    }

    @Test
    void clickSelectsShiftAddsAndARectangleSelectsWhatIsInside() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects().withSeamAdded(Seam.of(0, 1, 1, 3, true)));
        SelectTool t = new SelectTool(ed);
        ed.click(t, 0.1, 0.1);
        assertThat(ed.selection()).isEqualTo(Selection.ofPiece(0));
        ed.press(t, 0.4, 0.1, InputEvent.SHIFT_DOWN_MASK, 1);
        ed.release(t, 0.4, 0.1);
        assertThat(ed.selection().pieces()).containsExactly(0, 1);
        ed.click(t, 0.7, 0.7);
        assertThat(ed.selection().isEmpty()).isTrue();
        // a rectangle around the front only
        ed.dragLine(t, -0.05, -0.05, 0.25, 0.35, 5);
        assertThat(ed.selection()).isEqualTo(Selection.ofPiece(0));
        // a click on a sewn edge selects the seam
        ed.click(t, 0.301, 0.2);
        assertThat(ed.selection()).isEqualTo(Selection.ofSeam(0));
    }

    @Test
    void movingTwoPiecesMovesThemTogether() {
        Pattern start = Fixtures.twoRects();
        FakeEditor ed = new FakeEditor(start);
        ed.snapper().setEnabled(false);
        ed.select(Selection.ofPieces(List.of(0, 1)));
        SelectTool t = new SelectTool(ed);
        ed.dragLine(t, 0.1, 0.1, 0.1, 0.2, 4);
        assertThat(ed.current().pieces()).extracting(pc -> pc.ty()).containsExactly(0.25, 0.25);
        assertThat(ed.undo.getUndoPresentationName()).isEqualTo("Undo Move pieces");
        ed.undo.undo();
        assertThat(ed.current()).isEqualTo(start);
    }
}
