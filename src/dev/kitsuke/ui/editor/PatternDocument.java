package dev.kitsuke.ui.editor;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.OutlineValidator;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.ui.undo.StateEdit;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.Optional;
import java.util.function.Consumer;
import javax.swing.event.UndoableEditListener;
import javax.swing.undo.UndoableEditSupport;

/**
 * The pattern being edited, with its edit stream. The pattern is immutable, so an edit is a pair of
 * patterns (before, after); every accepted edit is posted to the {@link UndoableEditListener}s as a
 * {@link StateEdit} of patterns, so one {@code UndoManager} (the editor's own, or one shared with the rest of
 * the application) can undo it. An edit that would leave a piece's outline invalid is refused with a
 * {@link BadInputException} and changes nothing.
 */
public final class PatternDocument {
    private Pattern pattern;
    private final UndoableEditSupport undoSupport = new UndoableEditSupport(this);
    private final List<Consumer<Pattern>> listeners = new ArrayList<>();

    /** @param pattern the pattern to start from */
    public PatternDocument(Pattern pattern) {
        this.pattern = Objects.requireNonNull(pattern, "pattern");
    }

    /** @return the current pattern */
    public Pattern pattern() {
        return pattern;
    }

    /**
     * Applies an edit: checks every piece whose outline changed, then makes {@code after} current and
     * posts an undoable edit. Nothing happens when {@code after} equals the current pattern.
     *
     * @param name  what the edit does, for the Undo menu ("Move piece")
     * @param after the pattern after the edit
     * @throws BadInputException naming the piece when an outline would become invalid; nothing changes
     */
    public void apply(String name, Pattern after) {
        Optional<String> why = problem(pattern, after);
        if (why.isPresent()) throw new BadInputException(name, why.get());
        if (after.equals(pattern)) return;
        Pattern before = pattern;
        set(after);
        undoSupport.postEdit(new StateEdit<>(name, before, after, this::set));
    }

    /**
     * Replaces the pattern without an undoable edit (opening a file, or undoing one).
     *
     * @param p the new pattern
     */
    public void set(Pattern p) {
        pattern = Objects.requireNonNull(p, "pattern");
        for (Consumer<Pattern> l : List.copyOf(listeners)) l.accept(p);
    }

    /**
     * Tells what is wrong with {@code after}: the first piece (by index) whose outline differs from the
     * same piece of {@code before} and is not a valid outline.
     *
     * @param before the pattern before an edit
     * @param after  the pattern after it
     * @return "piece 'name' reason", the place in the editor's centimetres, or empty when every changed outline is valid
     */
    public static Optional<String> problem(Pattern before, Pattern after) {
        List<Piece> b = before.pieces(), a = after.pieces();
        for (int i = 0; i < a.size(); i++) {
            Piece p = a.get(i);
            if (i < b.size() && b.get(i).outline().equals(p.outline())) continue;
            Optional<OutlineValidator.Problem> why = OutlineValidator.find(p.outline());
            if (why.isPresent()) return Optional.of("piece '" + p.name() + "' " + inCm(p, why.get()));
        }
        return Optional.empty();
    }

    /**
     * @param piece the piece whose outline it is
     * @param why   what is wrong with the outline
     * @return the problem in one line, the place where the editor shows it, in centimetres as its rulers
     */
    static String inCm(Piece piece, OutlineValidator.Problem why) {
        if (!why.located()) return why.what();
        double[] at = piece.toLayout(why.x(), why.y(), new double[2]);
        return String.format(Locale.ROOT, "%s at (%.1f, %.1f) cm", why.what(), 100 * at[0], 100 * at[1]);
    }

    /** @param l called with the new pattern after every change (edits, undo, redo, {@link #set}) */
    public void addChangeListener(Consumer<Pattern> l) {
        listeners.add(l);
    }

    /** @param l removed from the change listeners */
    public void removeChangeListener(Consumer<Pattern> l) {
        listeners.remove(l);
    }

    /** @param l receives every accepted edit as a {@link StateEdit} of patterns */
    public void addUndoableEditListener(UndoableEditListener l) {
        undoSupport.addUndoableEditListener(l);
    }

    /** @param l removed from the edit stream */
    public void removeUndoableEditListener(UndoableEditListener l) {
        undoSupport.removeUndoableEditListener(l);
    }
}
