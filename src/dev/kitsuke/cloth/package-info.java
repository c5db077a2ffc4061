/**
 * The cloth core (PAPER.md A3): {@link dev.kitsuke.cloth.ClothModel} (immutable rest shape and
 * connectivity, built once) and {@link dev.kitsuke.cloth.ClothState} (positions, tracked body points,
 * pins); the velocity-free {@link dev.kitsuke.cloth.Relaxer} with its {@link dev.kitsuke.cloth.RelaxParams};
 * adaptive √3 refinement with the paper's edge-versus-body test ({@link dev.kitsuke.cloth.Sqrt3Refiner});
 * and the quality figures ({@link dev.kitsuke.cloth.ClothQuality}). Metres throughout.
 */
package dev.kitsuke.cloth;
