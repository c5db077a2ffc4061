/**
 * The Swing user interface: {@link dev.kitsuke.ui.MainFrame} (3D view left, 2D pattern editor
 * right, menus, toolbar, status bar). Sub-packages hold the two panes.
 */
package dev.kitsuke.ui;
