package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;

/**
 * What the editor's tools and commands work on: the document, the selection, a preview of an edit in
 * progress, snapping and the status bar. The editor panel implements it; tests implement it without a
 * window.
 */
public interface EditorContext {
    /** @return the document being edited */
    PatternDocument document();

    /** @return the pattern to show and hit-test: the preview while a drag is in progress, else the document's */
    default Pattern pattern() {
        Pattern p = preview();
        return p != null ? p : document().pattern();
    }

    /** @return the previewed pattern of a drag in progress, or null */
    Pattern preview();

    /** @param p the pattern a drag would make, shown until cleared; null clears it */
    void setPreview(Pattern p);

    /** @return the selection */
    Selection selection();

    /** @param s the new selection */
    void select(Selection s);

    /** @return the snapping settings */
    Snapper snapper();

    /**
     * @param pixels a distance on screen
     * @return that distance in pattern metres at the current zoom
     */
    double metres(double pixels);

    /** @param message a note for the status bar */
    void status(String message);

    /** @param message why an edit was refused, shown as a warning in the status bar */
    void refuse(String message);

    /** Asks for the canvas to be drawn again. */
    void repaint();
}
