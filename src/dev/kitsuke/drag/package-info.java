/**
 * Dragging a dressed garment over the body (PAPER.md Technique 2 and A2; Fig. 5, 6, 7, 10, 11).
 * On grab a {@link dev.kitsuke.drag.DependencyTree} (a shortest-path tree over the cloth edges, rooted at
 * the grabbed vertex, with the pin attenuation) is built once; each mouse move the {@link dev.kitsuke.drag.Dragger}
 * propagates the drag vector down the tree, turning it to follow the body surface
 * ({@link dev.kitsuke.drag.DragPropagator}), and relaxes the cloth. The comparison modes of the paper
 * (vertex drag, rigid drag, propagation along the cloth's own surface, naive pins) are
 * {@link dev.kitsuke.drag.DragMode} and {@link dev.kitsuke.drag.PinMode} values. Metres throughout.
 */
package dev.kitsuke.drag;
