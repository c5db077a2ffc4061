package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.ui.undo.EditHistory;
import dev.kitsuke.ui.undo.StateEdit;
import dev.kitsuke.ui.view3d.View3DPanel;
import dev.kitsuke.wrap.StrokeSet;
import java.util.ArrayList;
import java.util.List;
import javax.swing.Action;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * Undo and redo of the left pane's edits, without a window: each round trip gives back the state
 * before and after the edit exactly (stroke sets equal, garment positions and pins bit for bit).
 */
class DressingUndoTest {
    private static Body body;
    private static DefaultScene scene;

    @BeforeAll
    static void load() {
        body = BodyLoader.loadDefault(new ArrayList<>());
        scene = DefaultScene.create();
    }

    private final List<DressingPane> opened = new ArrayList<>();

    /** Closes the panes' relaxation and GL views (a GL context left open keeps later tests from theirs). */
    @AfterEach
    void close() throws Exception {
        Edt.call(() -> {
            for (DressingPane p : opened) {
                p.shutDown();
                p.view().dispose();
            }
            return null;
        });
    }

    private DressingPane pane(EditHistory history) throws Exception {
        DressingPane pane = Edt.call(() -> {
            DressingPane p = new DressingPane(View3DPanel.open(), new StatusBar(), scene::pattern, () -> 0.03, List.of(), history);
            p.setBody(body, null, scene.bodyStrokes());
            return p;
        });
        opened.add(pane);
        return pane;
    }

    private static Action action(DressingPane p, String name) {
        for (Action a : p.menuActions()) {
            if (a != null && name.equals(a.getValue(Action.NAME))) return a;
        }
        throw new AssertionError("no action " + name);
    }

    private static void awaitWrap(DressingPane p) throws Exception {
        for (int i = 0; i < 1200 && Edt.call(p::wrapping); i++) Thread.sleep(50);
        assertThat(Edt.call(p::wrapping)).as("wrap finished within a minute").isFalse();
    }

    /** Waits until relaxation has moved the garment away from a snapshot. */
    private static void awaitMoved(Garment g, Garment.Snapshot from) throws Exception {
        for (int i = 0; i < 200 && g.snapshot().sameCloth(from); i++) Thread.sleep(50);
        assertThat(g.snapshot().sameCloth(from)).as("relaxation moved the cloth within 10 s").isFalse();
    }

    private static Garment.Snapshot wrapped(DressingPane p) throws Exception {
        Edt.call(p::wrap);
        awaitWrap(p);
        return Edt.call(() -> p.garment().snapshot());
    }

    /** Undoes the last step and checks the state, then redoes it and checks again. */
    private static void roundTrip(EditHistory h, String name, Runnable atBefore, Runnable atAfter) throws Exception {
        assertThat(Edt.call(h::getUndoPresentationName)).isEqualTo("Undo " + name);
        assertThat(Edt.call(h::undoStep)).isEqualTo("Undo " + name);
        Edt.call(() -> {
            atBefore.run();
            return null;
        });
        assertThat(Edt.call(h::redoStep)).isEqualTo("Redo " + name);
        Edt.call(() -> {
            atAfter.run();
            return null;
        });
    }

    private static void assertSame(Garment.Snapshot now, Garment.Snapshot expected) {
        assertThat(now.model()).isSameAs(expected.model());
        assertThat(now.pos()).containsExactly(expected.pos());
        assertThat(now.pinned()).containsExactly(expected.pinned());
    }

    @Test
    void strokeEditsRoundTripToEqualStrokeSets() throws Exception {
        EditHistory h = new EditHistory();
        DressingPane p = pane(h);
        StrokeSet start = Edt.call(p::strokes);
        assertThat(start.size()).isPositive();
        Edt.call(() -> {
            p.setStrokes(start.withRemoved(0), "one stroke removed");
            return null;
        });
        StrokeSet removed = Edt.call(p::strokes);
        Edt.call(() -> {
            action(p, "Renumber").actionPerformed(null);
            return null;
        });
        StrokeSet renumbered = Edt.call(p::strokes);
        assertThat(renumbered).isNotEqualTo(removed);
        Edt.call(() -> {
            action(p, "Clear strokes").actionPerformed(null);
            return null;
        });
        roundTrip(h, "Clear strokes", () -> assertThat(p.strokes()).isEqualTo(renumbered), () -> assertThat(p.strokes()).isEqualTo(StrokeSet.EMPTY));
        assertThat(Edt.call(h::undoStep)).isEqualTo("Undo Clear strokes");
        roundTrip(h, "Renumber strokes", () -> assertThat(p.strokes()).isEqualTo(removed), () -> assertThat(p.strokes()).isEqualTo(renumbered));
        assertThat(Edt.call(h::undoStep)).isEqualTo("Undo Renumber strokes");
        roundTrip(h, "Edit strokes", () -> assertThat(p.strokes()).isEqualTo(start), () -> assertThat(p.strokes()).isEqualTo(removed));
    }

    @Test
    void wrapRelaxationAndGarmentEditsRoundTripBitForBit() throws Exception {
        EditHistory h = new EditHistory();
        DressingPane p = pane(h);
        StrokeSet strokes = Edt.call(p::strokes);
        Garment.Snapshot dressed = wrapped(p);
        Garment g = Edt.call(p::garment);
        // what a garment step keeps: positions, pins and contacts, no more
        assertThat(dressed.bytes()).isEqualTo(14L * g.model().vertexCount);
        roundTrip(h, "Wrap", () -> {
            assertThat(p.garment()).isNull();
            assertThat(p.strokes()).isEqualTo(strokes);
        }, () -> {
            assertThat(p.garment()).isSameAs(g);
            assertSame(g.snapshot(), dressed);
        });

        // a Relax run, on to off, is one step
        ToggleAction relax = (ToggleAction) action(p, "Relax");
        Edt.call(() -> {
            relax.setOn(true);
            return null;
        });
        awaitMoved(g, dressed);
        Edt.call(() -> {
            relax.setOn(false);
            return null;
        });
        Garment.Snapshot relaxed = Edt.call(g::snapshot);
        roundTrip(h, DressingHistory.RELAX, () -> assertSame(g.snapshot(), dressed), () -> assertSame(g.snapshot(), relaxed));

        // a pin and a drag (as the 3D tools do: a snapshot at the start, one edit at the end)
        Garment.Snapshot pinned = Edt.call(() -> {
            Garment.Snapshot before = g.snapshot();
            boolean[] pins = before.pinned().clone();
            pins[7] = true;
            g.restore(new Garment.Snapshot(before.model(), before.pos(), pins, before.contact(), before.quality()));
            p.recordGarmentChange("Pin", before);
            return g.snapshot();
        });
        roundTrip(h, "Pin", () -> assertSame(g.snapshot(), relaxed), () -> assertSame(g.snapshot(), pinned));
        StateEdit<?> pin = (StateEdit<?>) Edt.call(h::lastEdit);
        Garment.Snapshot dragged = Edt.call(() -> {
            Garment.Snapshot before = g.snapshot();
            float[] pos = before.pos().clone();
            pos[3 * 7] += 0.01f;
            g.restore(new Garment.Snapshot(before.model(), pos, before.pinned(), before.contact(), before.quality()));
            p.recordGarmentChange("Drag", before);
            return g.snapshot();
        });
        roundTrip(h, "Drag", () -> assertSame(g.snapshot(), pinned), () -> assertSame(g.snapshot(), dragged));
        // the drag starts where the pin ended: the two steps share that snapshot
        assertThat(((StateEdit<?>) Edt.call(h::lastEdit)).before()).isSameAs(pin.after());

        // undo all the way back and redo all the way forward
        while (Edt.call(h::canUndo)) Edt.call(h::undoStep);
        assertThat(Edt.call(p::garment)).isNull();
        while (Edt.call(h::canRedo)) Edt.call(h::redoStep);
        assertThat(Edt.call(p::garment)).isSameAs(g);
        assertSame(Edt.call(g::snapshot), dragged);
    }

    @Test
    void undoWhileRelaxingEndsTheRunAndUndoesIt() throws Exception {
        EditHistory h = new EditHistory();
        DressingPane p = pane(h);
        Garment.Snapshot dressed = wrapped(p);
        Garment g = Edt.call(p::garment);
        ToggleAction relax = (ToggleAction) action(p, "Relax");
        Edt.call(() -> {
            relax.setOn(true);
            return null;
        });
        awaitMoved(g, dressed);
        assertThat(Edt.call(h::undoStep)).isEqualTo("Undo " + DressingHistory.RELAX);
        assertThat(relax.isOn()).isFalse();
        assertSame(Edt.call(g::snapshot), dressed);
        assertThat(Edt.call(h::getUndoPresentationName)).isEqualTo("Undo Wrap");
    }

    @Test
    void aRelaxRunIsAPendingStepAsSoonAsItChangesTheGarment() throws Exception {
        EditHistory h = new EditHistory();
        DressingPane p = pane(h);
        Garment.Snapshot dressed = wrapped(p);
        Garment g = Edt.call(p::garment);
        // as after opening a project: nothing to undo before the run
        Edt.call(() -> {
            h.discardAllEdits();
            ((ToggleAction) action(p, "Relax")).setOn(true);
            return null;
        });
        for (int i = 0; i < 200 && Edt.call(h::pending) == null; i++) Thread.sleep(50);
        assertThat(Edt.call(h::canUndo)).isFalse();
        assertThat(Edt.call(h::canUndoStep)).as("Undo is possible while Relax runs").isTrue();
        assertThat(Edt.call(h::undoStepName)).isEqualTo("Undo " + DressingHistory.RELAX);
        // ending it (as Quit, New and Open do) posts the run and turns Relax off
        Edt.call(() -> {
            h.endPending();
            return null;
        });
        assertThat(Edt.call(h::pending)).isNull();
        assertThat(action(p, "Relax").getValue(Action.SELECTED_KEY)).isEqualTo(false);
        assertThat(Edt.call(h::getUndoPresentationName)).isEqualTo("Undo " + DressingHistory.RELAX);
        Edt.call(h::undoStep);
        assertSame(Edt.call(g::snapshot), dressed);
    }

    @Test
    void aDragWhileRelaxingSplitsTheRunIntoStepsAroundIt() throws Exception {
        EditHistory h = new EditHistory();
        DressingPane p = pane(h);
        Garment.Snapshot dressed = wrapped(p);
        Garment g = Edt.call(p::garment);
        ToggleAction relax = (ToggleAction) action(p, "Relax");
        Edt.call(() -> {
            relax.setOn(true);
            return null;
        });
        awaitMoved(g, dressed);
        Garment.Snapshot[] drag = Edt.call(() -> {
            Garment.Snapshot before = g.snapshot();
            float[] pos = before.pos().clone();
            pos[3 * 7 + 1] += 0.02f;
            g.restore(new Garment.Snapshot(before.model(), pos, before.pinned(), before.contact(), before.quality()));
            p.recordGarmentChange("Drag", before);
            return new Garment.Snapshot[] {before, ((Garment.Snapshot) ((StateEdit<?>) h.lastEdit()).after())};
        });
        awaitMoved(g, drag[1]);
        Edt.call(() -> {
            relax.setOn(false);
            return null;
        });
        Garment.Snapshot end = Edt.call(g::snapshot);
        roundTrip(h, DressingHistory.RELAX, () -> assertSame(g.snapshot(), drag[1]), () -> assertSame(g.snapshot(), end));
        Edt.call(h::undoStep);
        roundTrip(h, "Drag", () -> assertSame(g.snapshot(), drag[0]), () -> assertSame(g.snapshot(), drag[1]));
        Edt.call(h::undoStep);
        roundTrip(h, DressingHistory.RELAX, () -> assertSame(g.snapshot(), dressed), () -> assertSame(g.snapshot(), drag[0]));
    }

    @Test
    void refineIsAStepAndARefinedWrapRoundTrips() throws Exception {
        EditHistory h = new EditHistory();
        DressingPane p = pane(h);
        ToggleAction refine = (ToggleAction) action(p, "Refine");
        Edt.call(() -> {
            refine.setOn(true);
            return null;
        });
        roundTrip(h, "Refine on", () -> assertThat(refine.isOn()).isFalse(), () -> assertThat(refine.isOn()).isTrue());
        Garment.Snapshot dressed = wrapped(p);
        Garment g = Edt.call(p::garment);
        assertThat(g.model().vertexCount).as("refined").isGreaterThan(g.mesh().vertexCount());
        roundTrip(h, "Wrap", () -> assertThat(p.garment()).isNull(), () -> {
            assertThat(p.garment()).isSameAs(g);
            assertSame(g.snapshot(), dressed);
        });
    }

    @Test
    void aCancelledWrapLeavesNoStep() throws Exception {
        EditHistory h = new EditHistory();
        DressingPane p = pane(h);
        assertThat(Edt.call(() -> {
            Object t = p.wrap();
            assertThat(h.undoStep()).startsWith("Wait for the wrap");
            p.cancelWrap();
            return t;
        })).as("a wrap started").isNotNull();
        awaitWrap(p);
        assertThat(Edt.call(p::garment)).isNull();
        assertThat(Edt.call(h::canUndo)).isFalse();
    }
}
