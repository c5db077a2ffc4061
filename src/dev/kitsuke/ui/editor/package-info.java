/**
 * The 2D pattern editor: {@link dev.kitsuke.ui.editor.PatternCanvas} (grid in real units, pan,
 * zoom), its {@link dev.kitsuke.ui.editor.ViewTransform}, drawing {@link dev.kitsuke.ui.editor.CanvasLayer layers}
 * and the {@link dev.kitsuke.ui.editor.EditorTool} interface that each editing gesture implements.
 */
package dev.kitsuke.ui.editor;
