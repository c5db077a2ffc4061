package dev.kitsuke.ui.undo;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.Supplier;
import javax.swing.UIManager;
import javax.swing.event.ChangeEvent;
import javax.swing.event.ChangeListener;
import javax.swing.undo.UndoManager;
import javax.swing.undo.UndoableEdit;

/**
 * The window-wide undo history: an {@link UndoManager} keeping the last {@value #LEVELS} edits, that
 * tells its {@link ChangeListener}s after every edit added, undone or redone and after
 * {@link #discardAllEdits} (on the event thread, where edits are made). A project file's dirty flag
 * listens here: the window is clean while {@link #lastEdit()} is the edit it was saved after.
 * <p>
 * Before an undo or redo through {@link #undoStep} or {@link #redoStep}, each gate runs: it may finish
 * work under way (Relax turned off records its run as an edit first) or refuse the step with a reason.
 * Such work, once it has changed something, is a {@linkplain #setPending pending step}: Undo is possible
 * and names it, and the window has unsaved changes, before its edit is posted.
 */
public class EditHistory extends UndoManager {
    private static final long serialVersionUID = 1L;
    /** How many edits are kept (the oldest go first). */
    public static final int LEVELS = 200;

    private final transient List<ChangeListener> listeners = new ArrayList<>();
    private final transient List<Supplier<String>> gates = new ArrayList<>();
    private final transient List<Consumer<String>> reporters = new ArrayList<>();
    /** The step that work under way becomes when it ends, or null; and what ends it. */
    private transient String pending;
    private transient Runnable endPending;

    /** An empty history keeping {@value #LEVELS} edits. */
    public EditHistory() {
        setLimit(LEVELS);
    }

    /** @param l told after every change of the history (edit added, undone, redone, all discarded) */
    public void addChangeListener(ChangeListener l) {
        listeners.add(l);
    }

    /** @param l no longer told */
    public void removeChangeListener(ChangeListener l) {
        listeners.remove(l);
    }

    /**
     * @param gate run before every {@link #undoStep} and {@link #redoStep}: returns null to let it go on
     *             (after finishing what it must), or one line saying why it cannot happen now
     */
    public void addGate(Supplier<String> gate) {
        gates.add(gate);
    }

    /** @param r told what each {@link #undoStep} and {@link #redoStep} did, in one line (a status bar) */
    public void addReporter(Consumer<String> r) {
        reporters.add(r);
    }

    /** @return the edit an undo would undo now (null when none): the identity a saved file remembers */
    public UndoableEdit lastEdit() {
        return editToBeUndone();
    }

    /**
     * Says that work under way has changed something and becomes an edit when it ends (a Relax run).
     *
     * @param name what its edit will be called ("Relax")
     * @param end  ends the work, which posts its edit and {@linkplain #clearPending clears} this
     */
    public void setPending(String name, Runnable end) {
        pending = name;
        endPending = end;
        fire();
    }

    /** The work under way ended (its edit, if it changed anything, is posted or about to be). */
    public void clearPending() {
        if (pending == null) return;
        pending = null;
        endPending = null;
        fire();
    }

    /** @return the name of the step that work under way becomes when it ends, or null when there is none */
    public String pending() {
        return pending;
    }

    /** Ends the work under way, if any, so that its edit is in the history (before a project is closed). */
    public void endPending() {
        Runnable end = endPending;
        if (end != null) end.run();
    }

    /** @return whether {@link #undoStep} has something to undo: an edit, or a pending step it ends first */
    public boolean canUndoStep() {
        return pending != null || canUndo();
    }

    /**
     * @return whether {@link #redoStep} has something to redo: an undone edit, and no pending step (which,
     *         once posted, leaves nothing to redo)
     */
    public boolean canRedoStep() {
        return pending == null && canRedo();
    }

    /** @return what {@link #undoStep} would undo, for a menu ("Undo Relax", "Undo Move piece") */
    public String undoStepName() {
        return pending != null ? UIManager.getString("AbstractUndoableEdit.undoText") + " " + pending : getUndoPresentationName();
    }

    @Override
    public synchronized boolean addEdit(UndoableEdit anEdit) {
        boolean added = super.addEdit(anEdit);
        fire();
        return added;
    }

    @Override
    public synchronized void undo() {
        super.undo();
        fire();
    }

    @Override
    public synchronized void redo() {
        super.redo();
        fire();
    }

    @Override
    public synchronized void discardAllEdits() {
        super.discardAllEdits();
        fire();
    }

    /**
     * Undoes the last edit, after the gates.
     *
     * @return what happened, for a status bar: "Undo Move piece", "Nothing to undo" or a gate's reason
     */
    public String undoStep() {
        String refused = passGates();
        if (refused != null) return report(refused);
        // the pending work becomes its edit, which is the one undone
        endPending();
        if (!canUndo()) return report("Nothing to undo");
        String what = getUndoPresentationName();
        undo();
        return report(what);
    }

    /**
     * Redoes the last undone edit, after the gates; nothing while work under way is pending.
     *
     * @return what happened: "Redo Move piece", "Nothing to redo" or a gate's reason
     */
    public String redoStep() {
        // a pending step would be posted by the gates and leave nothing to redo: the work goes on instead
        if (pending != null) return report("Nothing to redo");
        String refused = passGates();
        if (refused != null) return report(refused);
        if (!canRedo()) return report("Nothing to redo");
        String what = getRedoPresentationName();
        redo();
        return report(what);
    }

    private String passGates() {
        for (Supplier<String> g : List.copyOf(gates)) {
            String why = g.get();
            if (why != null) return why;
        }
        return null;
    }

    private String report(String line) {
        for (Consumer<String> r : List.copyOf(reporters)) r.accept(line);
        return line;
    }

    private void fire() {
        ChangeEvent e = new ChangeEvent(this);
        for (ChangeListener l : List.copyOf(listeners)) l.stateChanged(e);
    }
}
