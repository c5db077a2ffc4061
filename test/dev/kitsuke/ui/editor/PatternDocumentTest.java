package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.ui.undo.StateEdit;
import java.util.ArrayList;
import java.util.List;
import javax.swing.undo.UndoManager;
import javax.swing.undo.UndoableEdit;
import org.junit.jupiter.api.Test;

class PatternDocumentTest {
    @Test
    void editsAreUndoneAndRedoneThroughTheEditStream() {
        Pattern start = Fixtures.twoRects();
        PatternDocument doc = new PatternDocument(start);
        UndoManager undo = new UndoManager();
        List<UndoableEdit> stream = new ArrayList<>();
        doc.addUndoableEditListener(e -> {
            stream.add(e.getEdit());
            undo.addEdit(e.getEdit());
        });
        List<Pattern> seen = new ArrayList<>();
        doc.addChangeListener(seen::add);
        Pattern moved = SelectTool.translated(start, List.of(0), 0.05, 0);
        doc.apply("Move piece", moved);
        Pattern flipped = moved.withPiece(1, moved.pieces().get(1).withFlipped(true));
        doc.apply("Flip", flipped);
        assertThat(stream).extracting(UndoableEdit::getPresentationName).containsExactly("Move piece", "Flip");
        assertThat(((StateEdit<?>) stream.get(0)).before()).isEqualTo(start);
        undo.undo();
        assertThat(doc.pattern()).isEqualTo(moved);
        undo.undo();
        assertThat(doc.pattern()).isEqualTo(start);
        undo.redo();
        assertThat(doc.pattern()).isEqualTo(moved);
        assertThat(seen).containsExactly(moved, flipped, moved, start, moved);
        // an edit that changes nothing posts nothing
        doc.apply("Nothing", moved);
        assertThat(stream).hasSize(2);
    }

    @Test
    void anInvalidOutlineIsRefusedAndChangesNothing() {
        Pattern start = Fixtures.twoRects();
        PatternDocument doc = new PatternDocument(start);
        List<UndoableEdit> stream = new ArrayList<>();
        doc.addUndoableEditListener(e -> stream.add(e.getEdit()));
        Pattern bowtie = start.withPiece(0, start.pieces().get(0).withOutline(Outline.polygon(0, 0, 0.2, 0.3, 0.2, 0, 0, 0.3)));
        // the crossing at (0.1, 0.15) in the piece, laid out at (0.1, 0.15): where the editor's rulers show it
        assertThatThrownBy(() -> doc.apply("Move point", bowtie)).isInstanceOf(BadInputException.class)
                .hasMessage("Move point: piece 'front' outline crosses itself at (20.0, 30.0) cm");
        Pattern flat = start.withPiece(1, start.pieces().get(1).withOutline(Outline.polygon(0, 0, 0.1, 0, 0.2, 0)));
        assertThatThrownBy(() -> doc.apply("Scale", flat)).isInstanceOf(BadInputException.class).hasMessageContaining("piece 'back'");
        assertThat(doc.pattern()).isEqualTo(start);
        assertThat(stream).isEmpty();
    }
}
