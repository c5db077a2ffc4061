package dev.kitsuke.ui;

import dev.kitsuke.ui.undo.EditHistory;
import dev.kitsuke.ui.undo.StateEdit;
import dev.kitsuke.wrap.StrokeSet;
import java.util.function.Consumer;
import javax.swing.Action;

/**
 * Posts the 3D side's edits to the window's {@link EditHistory}: strokes (old and new sets), garment
 * edits (snapshots before and after: drags, pins, a relaxation run) and scene changes (a wrap, another
 * body: references to the garments, bodies and stroke sets before and after, no copies) and the
 * switch of a wrap setting (Refine). An edit that changes nothing posts nothing.
 */
final class DressingHistory {
    /** The name of a relaxation run's edit. */
    static final String RELAX = "Relax";

    private final EditHistory history;
    private final GarmentView shown;
    private final Consumer<Garment> restored;
    private Garment.Snapshot lastAfter;

    /**
     * @param history  the window's history
     * @param shown    the garment view (its relaxation runs are edits)
     * @param restored told after a garment was put back by an undo or redo, to show it
     */
    DressingHistory(EditHistory history, GarmentView shown, Consumer<Garment> restored) {
        this.history = history;
        this.shown = shown;
        this.restored = restored;
    }

    /** @return the window's history */
    EditHistory history() {
        return history;
    }

    /**
     * Posts a stroke edit.
     *
     * @param name   what it did
     * @param before the strokes before
     * @param after  the strokes after
     * @param apply  shows a stroke set without posting an edit
     */
    void strokes(String name, StrokeSet before, StrokeSet after, Consumer<StrokeSet> apply) {
        if (!before.equals(after)) history.addEdit(new StateEdit<>(name, before, after, apply));
    }

    /**
     * Posts an edit of a garment from a snapshot to the garment as it is now. While it relaxes, its run
     * so far becomes an edit of its own, ending where this one began, and the run goes on from now.
     *
     * @param name   what it did ("Drag", "Pin")
     * @param g      the garment
     * @param before a snapshot of it before the edit
     */
    void garment(String name, Garment g, Garment.Snapshot before) {
        Garment.Snapshot now = g.snapshot();
        Garment.Snapshot runFrom = shown.restartRelaxing(g, now);
        if (runFrom != null) post(RELAX, g, runFrom, before);
        post(name, g, before, now);
    }

    /**
     * A relaxation run has begun to change the garment: until it ends, the history holds it as a pending
     * step, so that Undo can end and undo it and the project counts as changed.
     *
     * @param end ends the run (Relax off), which posts it
     */
    void relaxing(Runnable end) {
        if (history.pending() == null) history.setPending(RELAX, end);
    }

    /**
     * Posts a relaxation run that ended (the {@link RelaxLoop.Recorder}).
     *
     * @param g    the garment relaxed
     * @param from a snapshot where the run started
     */
    void relaxed(Garment g, Garment.Snapshot from) {
        history.clearPending();
        post(RELAX, g, from, g.snapshot());
    }

    private void post(String name, Garment g, Garment.Snapshot before, Garment.Snapshot after) {
        if (before.sameCloth(after)) return;
        // one edit usually starts where the last ended: share that snapshot rather than keep two copies
        if (lastAfter != null && before != lastAfter && before.sameCloth(lastAfter)) before = lastAfter;
        lastAfter = after;
        history.addEdit(new StateEdit<>(name, before, after, s -> {
            g.restore(s);
            restored.accept(g);
        }));
    }

    /**
     * Posts the switch of a setting that the next wrap uses (Refine).
     *
     * @param name   the setting
     * @param toggle its toggle
     * @param on     its new state
     */
    void toggled(String name, ToggleAction toggle, boolean on) {
        history.addEdit(new StateEdit<>(name + (on ? " on" : " off"), !on, on, v -> toggle.putValue(Action.SELECTED_KEY, v)));
    }

    /**
     * Posts a change of the scene (a wrap, another body).
     *
     * @param name   what it did
     * @param before the scene before
     * @param after  the scene after
     * @param apply  shows a scene without posting an edit
     * @param <S>    the scene's type
     */
    <S> void scene(String name, S before, S after, Consumer<S> apply) {
        if (!before.equals(after)) history.addEdit(new StateEdit<>(name, before, after, apply));
    }
}
