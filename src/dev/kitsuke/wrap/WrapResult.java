package dev.kitsuke.wrap;

import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.pattern.PatternMesh;

/**
 * A dressed garment.
 *
 * @param mesh    the meshed pattern it was made from
 * @param model   the cloth
 * @param state   its positions on the body, tracked
 * @param quality its quality figures, measured by the exact checks
 * @param millis  how long the wrap took (milliseconds, wall clock)
 */
public record WrapResult(PatternMesh mesh, ClothModel model, ClothState state, ClothQuality quality, long millis) {
}
