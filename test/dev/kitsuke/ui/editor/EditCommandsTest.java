package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import java.util.List;
import org.junit.jupiter.api.Test;

class EditCommandsTest {
    private static Pattern sewn() {
        return Fixtures.twoRects().withSeamAdded(Seam.of(0, 1, 1, 3, true)).withStrokeAdded(1, new float[] {0, 0, 0.05f, 0});
    }

    @Test
    void flipTurnsTheSelectedPiecesOverAndUndoTurnsThemBack() {
        FakeEditor ed = new FakeEditor(sewn());
        assertThat(EditCommands.flip(ed)).isFalse();
        ed.select(Selection.ofPiece(1));
        assertThat(EditCommands.flip(ed)).isTrue();
        assertThat(ed.current().pieces()).extracting(Piece::flipped).containsExactly(false, true);
        assertThat(ed.messages.get(ed.messages.size() - 1)).isEqualTo("'back' now shows its back (inner) side");
        ed.undo.undo();
        assertThat(ed.current()).isEqualTo(sewn());
    }

    @Test
    void duplicateMirrorAndSelectAll() {
        FakeEditor ed = new FakeEditor(sewn());
        ed.select(Selection.ofPiece(0));
        assertThat(EditCommands.duplicate(ed)).isTrue();
        Pattern p = ed.current();
        assertThat(p.pieces()).extracting(Piece::name).containsExactly("front", "back", "front 2");
        assertThat(p.pieces().get(2).tx()).isCloseTo(0.13, within(1e-12));
        assertThat(ed.selection()).isEqualTo(Selection.ofPiece(2));
        assertThat(EditCommands.mirror(ed, true)).isTrue();
        assertThat(ed.current().pieces().get(2).outline().area()).isCloseTo(0.06, within(1e-12));
        assertThat(EditCommands.selectAll(ed)).isTrue();
        assertThat(ed.selection().pieces()).containsExactly(0, 1, 2);
    }

    @Test
    void deletingAPieceTakesItsSeamsAndStrokesAlong() {
        FakeEditor ed = new FakeEditor(sewn());
        ed.select(Selection.ofPiece(1));
        assertThat(EditCommands.deleteSelection(ed)).isTrue();
        assertThat(ed.current().pieces()).extracting(Piece::name).containsExactly("front");
        assertThat(ed.current().seams()).isEmpty();
        assertThat(ed.current().strokes()).isEmpty();
        assertThat(ed.selection().isEmpty()).isTrue();
        assertThat(EditCommands.deleteSelection(ed)).isFalse();
        ed.undo.undo();
        assertThat(ed.current()).isEqualTo(sewn());
    }

    @Test
    void reverseSeamAndDeleteSeam() {
        FakeEditor ed = new FakeEditor(sewn());
        ed.select(Selection.ofSeam(0));
        assertThat(EditCommands.reverseSeam(ed)).isTrue();
        assertThat(ed.current().seams().get(0).reversed()).isFalse();
        assertThat(EditCommands.deleteSelection(ed)).isTrue();
        assertThat(ed.current().seams()).isEmpty();
    }

    @Test
    void nudgeMovesPiecesOrTheSelectedPointAndRefusesAnInvalidPoint() {
        FakeEditor ed = new FakeEditor(sewn());
        ed.select(Selection.ofPieces(List.of(0, 1)));
        assertThat(EditCommands.nudge(ed, 0.001, 0)).isTrue();
        assertThat(ed.current().pieces()).extracting(Piece::tx).containsExactly(0.101, 0.401);
        // a point nudged across its piece's opposite side is refused
        Pattern thin = new Pattern(List.of(new Piece("thin", dev.kitsuke.pattern.Outline.polygon(0, 0, 0.1, 0, 0.1, 0.001, 0, 0.001))));
        FakeEditor ed2 = new FakeEditor(thin);
        ed2.select(Selection.ofPoint(0, 2));
        assertThat(EditCommands.nudge(ed2, 0, -0.002)).isFalse();
        assertThat(ed2.lastRefusal()).startsWith("Nudge point: piece 'thin' outline");
        assertThat(ed2.current()).isEqualTo(thin);
    }

    @Test
    void renameNeedsANewNonBlankName() {
        FakeEditor ed = new FakeEditor(sewn());
        ed.select(Selection.ofPiece(1));
        assertThat(EditCommands.rename(ed, "front")).isFalse();
        assertThat(ed.lastRefusal()).isEqualTo("There is already a piece named 'front'");
        assertThat(EditCommands.rename(ed, "  ")).isFalse();
        assertThat(EditCommands.rename(ed, " back panel ")).isTrue();
        assertThat(ed.current().pieces()).extracting(Piece::name).containsExactly("front", "back panel");
        assertThat(ed.current().seams()).isEqualTo(sewn().seams());
    }
}
