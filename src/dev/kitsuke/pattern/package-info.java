/**
 * Garment patterns: the immutable model ({@link dev.kitsuke.pattern.Pattern}, {@link dev.kitsuke.pattern.Piece},
 * {@link dev.kitsuke.pattern.Outline}, {@link dev.kitsuke.pattern.Edge}, {@link dev.kitsuke.pattern.Seam},
 * {@link dev.kitsuke.pattern.Stroke2D}), its validation ({@link dev.kitsuke.pattern.OutlineValidator}) and the
 * mesher that turns a pattern into one welded cloth mesh ({@link dev.kitsuke.pattern.PatternMesher}).
 * All lengths are metres; piece outlines live in each piece's own frame, placed in the editor layout by
 * a rotation and a translation.
 */
package dev.kitsuke.pattern;
