/**
 * The 3D view pane: {@link dev.kitsuke.ui.view3d.View3DPanel} shows the renderer's frames, turns
 * mouse and keys into camera moves, and lets {@link dev.kitsuke.ui.view3d.ViewPainter painters}
 * such as {@link dev.kitsuke.ui.view3d.StrokeLayer} draw over them.
 */
package dev.kitsuke.ui.view3d;
