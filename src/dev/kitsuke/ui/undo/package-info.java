/**
 * The window's edit history: {@link dev.kitsuke.ui.undo.EditHistory}, one
 * {@code javax.swing.undo.UndoManager} that every pane posts its undoable edits to (pattern edits,
 * strokes, wraps, drags and pins, relaxation, body changes), with listeners told after each change
 * of the history (for a dirty flag) and gates that may hold an undo back (a wrap under way).
 * <p>
 * Every edit is a {@link dev.kitsuke.ui.undo.StateEdit} or a pattern edit: the state of what changed
 * before and after, never the whole scene. Patterns and stroke sets are immutable, so their steps
 * hold two references; a garment step (drag, pin, relaxation run) holds snapshots of the cloth's
 * positions, pins and contacts, 14 bytes a vertex each (96 KB for the default T-shirt at 1 cm, 6,843
 * vertices), shared with the step before when it starts where that one ended; a wrap or a body change
 * holds references to the garments and bodies before and after.
 */
package dev.kitsuke.ui.undo;
