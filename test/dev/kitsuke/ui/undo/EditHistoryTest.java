package dev.kitsuke.ui.undo;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicReference;
import org.junit.jupiter.api.Test;

class EditHistoryTest {
    @Test
    void keepsTheLastLevelsAndTellsItsListenersOfEveryChange() {
        EditHistory h = new EditHistory();
        AtomicInteger changes = new AtomicInteger();
        h.addChangeListener(e -> changes.incrementAndGet());
        AtomicReference<String> value = new AtomicReference<>("0");
        for (int i = 1; i <= EditHistory.LEVELS + 5; i++) {
            String before = value.get(), after = Integer.toString(i);
            value.set(after);
            h.addEdit(new StateEdit<>("Set " + i, before, after, value::set));
        }
        assertThat(changes.get()).isEqualTo(EditHistory.LEVELS + 5);
        assertThat(h.getUndoPresentationName()).isEqualTo("Undo Set " + (EditHistory.LEVELS + 5));
        int undone = 0;
        while (h.canUndo()) {
            h.undoStep();
            undone++;
        }
        assertThat(undone).isEqualTo(EditHistory.LEVELS);
        // the five oldest edits were dropped: undo stops at the state after edit 5
        assertThat(value.get()).isEqualTo("5");
        assertThat(h.redoStep()).isEqualTo("Redo Set 6");
        assertThat(value.get()).isEqualTo("6");
        assertThat(changes.get()).isEqualTo(EditHistory.LEVELS + 5 + undone + 1);
    }

    @Test
    void aGateCanHoldAStepBackAndReportersHearWhatHappened() {
        EditHistory h = new EditHistory();
        List<String> heard = new ArrayList<>();
        h.addReporter(heard::add);
        AtomicReference<String> value = new AtomicReference<>("a");
        h.addEdit(new StateEdit<>("Rename", "a", "b", value::set));
        value.set("b");
        AtomicReference<String> gate = new AtomicReference<>("busy");
        h.addGate(gate::get);
        assertThat(h.undoStep()).isEqualTo("busy");
        assertThat(value.get()).isEqualTo("b");
        gate.set(null);
        assertThat(h.undoStep()).isEqualTo("Undo Rename");
        assertThat(value.get()).isEqualTo("a");
        assertThat(h.undoStep()).isEqualTo("Nothing to undo");
        assertThat(heard).containsExactly("busy", "Undo Rename", "Nothing to undo");
        assertThat(h.lastEdit()).isNull();
    }

    @Test
    void aPendingStepCanBeUndoneAndUndoEndsItFirst() {
        EditHistory h = new EditHistory();
        AtomicInteger changes = new AtomicInteger();
        h.addChangeListener(e -> changes.incrementAndGet());
        AtomicReference<String> value = new AtomicReference<>("a");
        assertThat(h.canUndoStep()).isFalse();
        // work under way that has changed the value: ending it posts its edit and clears it
        value.set("b");
        h.setPending("Relax", () -> {
            h.clearPending();
            h.addEdit(new StateEdit<>("Relax", "a", "b", value::set));
        });
        assertThat(changes.get()).isEqualTo(1);
        assertThat(h.canUndo()).isFalse();
        assertThat(h.canUndoStep()).isTrue();
        assertThat(h.undoStepName()).isEqualTo("Undo Relax");
        assertThat(h.undoStep()).isEqualTo("Undo Relax");
        assertThat(value.get()).isEqualTo("a");
        assertThat(h.pending()).isNull();
        assertThat(h.canUndoStep()).isFalse();
        assertThat(h.redoStep()).isEqualTo("Redo Relax");
        assertThat(value.get()).isEqualTo("b");
        // ending work that is not there does nothing
        h.endPending();
        assertThat(h.getUndoPresentationName()).isEqualTo("Undo Relax");
    }

    @Test
    void whileAStepIsPendingThereIsNothingToRedoAndTheRedoIsKept() {
        EditHistory h = new EditHistory();
        AtomicReference<String> value = new AtomicReference<>("b");
        h.addEdit(new StateEdit<>("Rename", "a", "b", value::set));
        h.undoStep();
        List<String> heard = new ArrayList<>();
        h.addReporter(heard::add);
        AtomicInteger ended = new AtomicInteger();
        h.setPending("Relax", ended::incrementAndGet);
        assertThat(h.canRedo()).isTrue();
        assertThat(h.canRedoStep()).as("the pending step, once posted, would leave nothing to redo").isFalse();
        assertThat(h.redoStep()).isEqualTo("Nothing to redo");
        assertThat(ended.get()).as("the work goes on").isZero();
        assertThat(value.get()).isEqualTo("a");
        h.clearPending();
        assertThat(h.canRedoStep()).isTrue();
        assertThat(h.redoStep()).isEqualTo("Redo Rename");
        assertThat(heard).containsExactly("Nothing to redo", "Redo Rename");
    }
}
