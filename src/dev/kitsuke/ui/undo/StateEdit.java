package dev.kitsuke.ui.undo;

import java.util.Objects;
import java.util.function.Consumer;
import javax.swing.undo.AbstractUndoableEdit;

/**
 * An edit as the state of one thing before and after it (immutable values or copies: a stroke set, a
 * garment's snapshot, the scene's references): undo applies the state before, redo the state after.
 * The edit holds exactly those two states, so its memory is what they take.
 *
 * @param <T> the state's type
 */
public final class StateEdit<T> extends AbstractUndoableEdit {
    private static final long serialVersionUID = 1L;

    private final String name;
    private final transient T before, after;
    private final transient Consumer<? super T> apply;

    /**
     * @param name   what the edit did ("Draw stroke"), for the Edit menu
     * @param before the state before
     * @param after  the state after
     * @param apply  makes a state current again, without posting an edit
     */
    public StateEdit(String name, T before, T after, Consumer<? super T> apply) {
        this.name = Objects.requireNonNull(name, "name");
        this.before = before;
        this.after = after;
        this.apply = Objects.requireNonNull(apply, "apply");
    }

    /** @return the state before the edit */
    public T before() {
        return before;
    }

    /** @return the state after the edit */
    public T after() {
        return after;
    }

    @Override
    public String getPresentationName() {
        return name;
    }

    @Override
    public void undo() {
        super.undo();
        apply.accept(before);
    }

    @Override
    public void redo() {
        super.redo();
        apply.accept(after);
    }
}
