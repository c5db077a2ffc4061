package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import javax.swing.undo.AbstractUndoableEdit;

/** One accepted edit of a {@link PatternDocument}: the patterns before and after it. */
public final class PatternEdit extends AbstractUndoableEdit {
    private static final long serialVersionUID = 1L;

    private final transient PatternDocument document;
    private final String name;
    private final transient Pattern before, after;

    /**
     * @param document the document edited
     * @param name     what the edit did ("Move piece")
     * @param before   the pattern before
     * @param after    the pattern after
     */
    public PatternEdit(PatternDocument document, String name, Pattern before, Pattern after) {
        this.document = document;
        this.name = name;
        this.before = before;
        this.after = after;
    }

    /** @return the pattern before the edit */
    public Pattern before() {
        return before;
    }

    /** @return the pattern after the edit */
    public Pattern after() {
        return after;
    }

    @Override
    public String getPresentationName() {
        return name;
    }

    @Override
    public void undo() {
        super.undo();
        document.set(before);
    }

    @Override
    public void redo() {
        super.redo();
        document.set(after);
    }
}
