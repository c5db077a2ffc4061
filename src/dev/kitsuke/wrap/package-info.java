/**
 * Dressing by corresponding strokes (PAPER.md Technique 1 and A1): strokes on the body and on a
 * dressed garment, the checks that refuse bad stroke pairs, the placement of the triangles under each
 * pattern stroke along its body stroke, and the growth of the rest of the garment
 * ({@link dev.kitsuke.wrap.Wrapper}, {@link dev.kitsuke.wrap.ClothGrower}).
 */
package dev.kitsuke.wrap;
