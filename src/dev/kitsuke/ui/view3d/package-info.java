/**
 * The 3D view pane: {@link dev.kitsuke.ui.view3d.View3DPanel} shows the renderer's frames and turns
 * mouse and keys into camera moves.
 */
package dev.kitsuke.ui.view3d;
