/**
 * The window's edit history: {@link dev.kitsuke.ui.undo.EditHistory}, one
 * {@code javax.swing.undo.UndoManager} that every pane posts its undoable edits to (pattern edits,
 * strokes, wraps, drags and pins, relaxation, body changes), with listeners told after each change
 * of the history (for a dirty flag) and gates that may hold an undo back (a wrap under way).
 */
package dev.kitsuke.ui.undo;
