/**
 * The 2D pattern editor: {@link dev.kitsuke.ui.editor.PatternCanvas} (grid in real units, pan,
 * zoom), its {@link dev.kitsuke.ui.editor.ViewTransform}, drawing {@link dev.kitsuke.ui.editor.CanvasLayer layers}
 * and the {@link dev.kitsuke.ui.editor.EditorTool} interface that each editing gesture implements.
 * <p>
 * {@link dev.kitsuke.ui.editor.PatternEditor} is the right pane: a tool bar, the canvas and a status line.
 * It edits a {@link dev.kitsuke.ui.editor.PatternDocument}, which refuses edits that would leave an
 * outline invalid and posts every accepted one as a {@link dev.kitsuke.ui.undo.StateEdit} (the
 * patterns before and after) to an {@code UndoManager}. One class per gesture:
 * {@link dev.kitsuke.ui.editor.SelectTool}, {@link dev.kitsuke.ui.editor.PointTool},
 * {@link dev.kitsuke.ui.editor.DrawPieceTool}, {@link dev.kitsuke.ui.editor.RotateTool},
 * {@link dev.kitsuke.ui.editor.ScaleTool}, {@link dev.kitsuke.ui.editor.SewTool},
 * {@link dev.kitsuke.ui.editor.StrokeTool}; the commands that are not gestures are in
 * {@link dev.kitsuke.ui.editor.EditCommands}. Tools see the editor through
 * {@link dev.kitsuke.ui.editor.EditorContext}, so they run headless in tests with synthetic events.
 */
package dev.kitsuke.ui.editor;
