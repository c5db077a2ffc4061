package dev.kitsuke.scenario;

import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.wrap.WrapResult;
import java.util.List;

/**
 * A scenario's garment after its steps.
 *
 * @param wrapQuality the quality figures of the scenario's wrap, before the steps
 * @param wrapMillis  how long that wrap took (milliseconds, wall clock)
 * @param garment     the garment after the last step: the wrap's, changed in place by pins, drags and
 *                    relaxation, or the one the last {@link Step.Wrap} made
 * @param pattern     the pattern the garment was made from (its strokes those of the last wrap)
 * @param steps       what each step did, in order
 * @param warnings    lines worth telling the user, each naming its step (a wrap step's unstroked-pieces hint:
 *                    {@code steps[2].wrap: strain up to 287 % with 2 pieces reached only through seams, …})
 */
public record Dressed(ClothQuality wrapQuality, long wrapMillis, WrapResult garment, Pattern pattern,
                      List<StepResult> steps, List<String> warnings) {
    /**
     * @param wrapQuality the wrap's figures
     * @param wrapMillis  its time
     * @param garment     the garment after the steps
     * @param pattern     its pattern
     * @param steps       the step results (copied)
     * @param warnings    the warning lines (copied)
     */
    public Dressed {
        steps = List.copyOf(steps);
        warnings = List.copyOf(warnings);
    }
}
