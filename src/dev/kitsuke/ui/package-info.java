/**
 * The Swing user interface: {@link dev.kitsuke.ui.MainFrame} (3D view left, 2D pattern editor
 * right, menus, toolbar, status bar) and {@link dev.kitsuke.ui.DressingPane}, the left pane's dressing
 * by strokes: strokes drawn in the 3D view, Wrap run off the event thread with its progress in the
 * {@link dev.kitsuke.ui.StatusBar}, the garment relaxed on demand and shown with its strain. Sub-packages
 * hold the two panes' views and tools.
 */
package dev.kitsuke.ui;
