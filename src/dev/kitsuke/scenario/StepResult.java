package dev.kitsuke.scenario;

import dev.kitsuke.cloth.ClothQuality;

/**
 * What one scenario step did (one entry of {@code metrics.json}'s {@code steps}).
 *
 * @param index            the step's index in the scenario
 * @param kind             pin, unpin, drag or relax
 * @param quality          the cloth's quality figures after the step
 * @param meanDisplacement mean distance the cloth vertices moved in the step, metres
 * @param maxDisplacement  largest distance a cloth vertex moved in the step, metres
 * @param pinned           pinned vertices after the step
 * @param pinnedMoved      largest distance a vertex pinned through the step moved (0 by design), metres
 */
public record StepResult(int index, String kind, ClothQuality quality, double meanDisplacement, double maxDisplacement,
                         int pinned, double pinnedMoved) {
}
