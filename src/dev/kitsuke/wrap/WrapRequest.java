package dev.kitsuke.wrap;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.pattern.Pattern;
import java.util.List;

/**
 * What a wrap needs (PAPER.md A1).
 *
 * @param body            the body, in metres
 * @param bones           its bones, or {@link BoneSet#none()}
 * @param pattern         the pattern, whose strokes (in order) pair with {@code bodyStrokes}
 * @param bodyStrokes     body stroke k at index k: #Q*3 raw points, each taken to the nearest surface point
 * @param edgeLength      target cloth edge length (metres)
 * @param growth          how the garment grows from the cloth placed under the strokes
 * @param params          relaxation weights
 * @param relaxIterations relaxation iterations after growth
 */
public record WrapRequest(Body body, BoneSet bones, Pattern pattern, List<float[]> bodyStrokes, double edgeLength,
                          GrowthMode growth, RelaxParams params, int relaxIterations) {
    /** Relaxation iterations after growth unless a request says otherwise. */
    public static final int DEFAULT_RELAX_ITERATIONS = 200;

    /**
     * A request with the defaults: growth from the cloth, default weights, {@value #DEFAULT_RELAX_ITERATIONS}
     * iterations.
     *
     * @param body        the body
     * @param bones       its bones
     * @param pattern     the pattern with its strokes
     * @param bodyStrokes the body strokes
     * @param edgeLength  target edge length (metres)
     * @return the request
     */
    public static WrapRequest of(Body body, BoneSet bones, Pattern pattern, List<float[]> bodyStrokes, double edgeLength) {
        return new WrapRequest(body, bones, pattern, bodyStrokes, edgeLength, GrowthMode.FROM_CLOTH, RelaxParams.defaults(),
                DEFAULT_RELAX_ITERATIONS);
    }

    /**
     * @param mode the growth mode
     * @return a copy growing that way
     */
    public WrapRequest withGrowth(GrowthMode mode) {
        return new WrapRequest(body, bones, pattern, bodyStrokes, edgeLength, mode, params, relaxIterations);
    }

    /**
     * @param iterations relaxation iterations after growth
     * @return a copy with that many
     */
    public WrapRequest withRelaxIterations(int iterations) {
        return new WrapRequest(body, bones, pattern, bodyStrokes, edgeLength, growth, params, iterations);
    }
}
