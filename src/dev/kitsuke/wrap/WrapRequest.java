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
 * @param clearance       height above the body at which the garment is placed and grown (metres, at
 *                        least the cloth offset); relaxation then lets it settle
 * @param params          relaxation weights
 * @param relaxIterations relaxation iterations after growth
 * @param refine          whether the garment is refined by adaptive √3 subdivision where its edges may cut
 *                        into the body, half way through the relaxation after growth (the Refine control;
 *                        default off)
 */
public record WrapRequest(Body body, BoneSet bones, Pattern pattern, List<float[]> bodyStrokes, double edgeLength,
                          GrowthMode growth, double clearance, RelaxParams params, int relaxIterations, boolean refine) {
    /** Relaxation iterations after growth unless a request says otherwise. */
    public static final int DEFAULT_RELAX_ITERATIONS = 200;
    /**
     * Default clearance: a garment with ease is wider than the body, and laid on the surface its ease
     * would overlap itself; 1.5 cm of clearance adds about 9 cm of girth, the ease of a loose T-shirt.
     */
    public static final double DEFAULT_CLEARANCE = 0.015;
    /**
     * Default gravity step while wrapping: small against the stretch phase, so the garment settles
     * without sagging (the relaxation moves positions directly; a large step stretches the cloth).
     */
    public static final float DEFAULT_GRAVITY_STEP = 2e-5f;

    /**
     * Checks the values.
     *
     * @throws IllegalArgumentException when a length or count is out of range
     */
    public WrapRequest {
        if (!(edgeLength > 0)) throw new IllegalArgumentException("edge length must be > 0, not " + edgeLength);
        if (!(clearance >= 0 && clearance < 0.2)) throw new IllegalArgumentException("clearance must lie in [0, 0.2) m, not " + clearance);
        if (relaxIterations < 0) throw new IllegalArgumentException("relaxation iterations must be >= 0, not " + relaxIterations);
    }

    /**
     * A request with the defaults: growth along the body at {@link #DEFAULT_CLEARANCE}, default weights
     * with full stiffness and {@link #DEFAULT_GRAVITY_STEP}, {@value #DEFAULT_RELAX_ITERATIONS} iterations.
     *
     * @param body        the body
     * @param bones       its bones
     * @param pattern     the pattern with its strokes
     * @param bodyStrokes the body strokes
     * @param edgeLength  target edge length (metres)
     * @return the request
     */
    public static WrapRequest of(Body body, BoneSet bones, Pattern pattern, List<float[]> bodyStrokes, double edgeLength) {
        return new WrapRequest(body, bones, pattern, bodyStrokes, edgeLength, GrowthMode.ALONG_BODY, DEFAULT_CLEARANCE,
                RelaxParams.defaults().withStiffness(1f).withGravityStep(DEFAULT_GRAVITY_STEP), DEFAULT_RELAX_ITERATIONS, false);
    }

    /**
     * @param mode the growth mode
     * @return a copy growing that way
     */
    public WrapRequest withGrowth(GrowthMode mode) {
        return new WrapRequest(body, bones, pattern, bodyStrokes, edgeLength, mode, clearance, params, relaxIterations, refine);
    }

    /**
     * @param params relaxation weights
     * @return a copy relaxing with them
     */
    public WrapRequest withParams(RelaxParams params) {
        return new WrapRequest(body, bones, pattern, bodyStrokes, edgeLength, growth, clearance, params, relaxIterations, refine);
    }

    /**
     * @param metres clearance above the body while placing and growing
     * @return a copy with that clearance
     */
    public WrapRequest withClearance(double metres) {
        return new WrapRequest(body, bones, pattern, bodyStrokes, edgeLength, growth, metres, params, relaxIterations, refine);
    }

    /**
     * @param iterations relaxation iterations after growth
     * @return a copy with that many
     */
    public WrapRequest withRelaxIterations(int iterations) {
        return new WrapRequest(body, bones, pattern, bodyStrokes, edgeLength, growth, clearance, params, iterations, refine);
    }

    /**
     * @param on whether to refine (adaptive √3) where the garment's edges may cut into the body
     * @return a copy that refines or not
     */
    public WrapRequest withRefine(boolean on) {
        return new WrapRequest(body, bones, pattern, bodyStrokes, edgeLength, growth, clearance, params, relaxIterations, on);
    }
}
