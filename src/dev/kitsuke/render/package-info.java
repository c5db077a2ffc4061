/**
 * The 3D view's rendering: an offscreen OpenGL 3.3 context on one thread (a hidden GLFW window, EGL
 * surfaceless, or OSMesa), the scene's GPU buffers and shaders, frames read back into images, the
 * orbiting {@link dev.kitsuke.render.Camera}, PNG capture, and the {@link dev.kitsuke.render.Palette}
 * shared with the 2D editor.
 */
package dev.kitsuke.render;
