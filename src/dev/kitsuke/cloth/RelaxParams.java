package dev.kitsuke.cloth;

/**
 * The weights of one {@link Relaxer} iteration (PAPER.md A3). Lengths in metres, per iteration.
 *
 * @param stiffness      fraction of the way each vertex moves toward the area-weighted mean of its
 *                       triangles' best-fit rest shapes (shape matching), in [0, 1]; default 1 (the Jacobi mean keeps a full step stable)
 * @param bending        fraction of the way the two vertices opposite an interior edge rotate about it
 *                       toward a 180° dihedral angle, in [0, 1]; default 0.05 (cloth is soft in bending)
 * @param friction       fraction of a touching vertex's gravity step along the body (its tangential part)
 *                       that friction takes away, in [0, 1]; default 0.9. Only the pull of gravity is
 *                       damped: the cloth's own forces still move touching vertices, so a garment can
 *                       settle while friction keeps it from sliding down the body
 * @param gravityStep    distance every free vertex moves toward the ground (-Y) per iteration; default
 *                       0.0001 m (0.1 mm)
 * @param clothOffset    distance kept between the cloth and the body surface; default 0.0025 m (2.5 mm)
 * @param contactSlack   a vertex closer to the body than clothOffset + contactSlack counts as touching
 *                       (friction applies to it); default 0.001 m
 * @param boneMargin     clearance kept around the bone capsules; default 0.0025 m
 * @param unflipDistance triangles whose three vertices lie within this distance of the body have their
 *                       front side turned back outward when it faces the body; default 0.05 m (as far as
 *                       {@link ClothQuality} looks for flips)
 * @param strainLimit    strain limit: after the Jacobi step, an edge longer than (1 + strainLimit) times
 *                       its rest length is shortened to that and one shorter than (1 - strainLimit) times
 *                       it lengthened to that (one Gauss-Seidel pass in edge order, as in Provot 1995), so
 *                       that gravity and collision pushes cannot stretch the cloth, or squeeze it flat
 *                       instead of letting it buckle into wrinkles; default 0.05
 * @param slackGravity   whether gravity leaves alone the cloth that hangs: a vertex below an edge stretched by
 *                       more than a fifth of the strain limit (1 %) is carried by that edge toward what holds
 *                       it, and gravity does not move it; loose cloth still falls as it would. Without it a
 *                       garment hanging from the shoulders creeps down a little every iteration, stretching as
 *                       it goes (the default T-shirt after 1000 iterations: 1.6 cm lower, strain max 36 %,
 *                       mean 2.0 %; with it 0.5 cm, 19.5 %, 1.5 %), which matters where the relaxation runs on
 *                       and on (Relax in the window). Default false: Wrap and the drags relax as they were measured
 */
public record RelaxParams(float stiffness, float bending, float friction, float gravityStep, float clothOffset,
                          float contactSlack, float boneMargin, float unflipDistance, float strainLimit, boolean slackGravity) {
    /**
     * Checks the ranges.
     *
     * @throws IllegalArgumentException when a weight is outside [0, 1] or a length is negative or not finite
     */
    public RelaxParams {
        unit("stiffness", stiffness);
        unit("bending", bending);
        unit("friction", friction);
        length("gravityStep", gravityStep);
        length("clothOffset", clothOffset);
        length("contactSlack", contactSlack);
        length("boneMargin", boneMargin);
        length("unflipDistance", unflipDistance);
        length("strainLimit", strainLimit);
    }

    private static void unit(String name, float v) {
        if (!(v >= 0 && v <= 1)) throw new IllegalArgumentException(name + " must lie in [0, 1], not " + v);
    }

    private static void length(String name, float v) {
        if (!(v >= 0 && Float.isFinite(v))) throw new IllegalArgumentException(name + " must be a finite length >= 0, not " + v);
    }

    /** @return the documented defaults */
    public static RelaxParams defaults() {
        return new RelaxParams(1.0f, 0.05f, 0.9f, 0.0001f, 0.0025f, 0.001f, 0.0025f, 0.05f, 0.05f, false);
    }

    /**
     * @param step gravity step per iteration, metres
     * @return a copy with that gravity step
     */
    public RelaxParams withGravityStep(float step) {
        return new RelaxParams(stiffness, bending, friction, step, clothOffset, contactSlack, boneMargin, unflipDistance, strainLimit, slackGravity);
    }

    /**
     * @param value shape-matching stiffness
     * @return a copy with that stiffness
     */
    public RelaxParams withStiffness(float value) {
        return new RelaxParams(value, bending, friction, gravityStep, clothOffset, contactSlack, boneMargin, unflipDistance, strainLimit, slackGravity);
    }

    /**
     * @param value bending weight
     * @return a copy with that bending weight
     */
    public RelaxParams withBending(float value) {
        return new RelaxParams(stiffness, value, friction, gravityStep, clothOffset, contactSlack, boneMargin, unflipDistance, strainLimit, slackGravity);
    }

    /**
     * @param value strain limit (|length / rest - 1|)
     * @return a copy with that strain limit
     */
    public RelaxParams withStrainLimit(float value) {
        return new RelaxParams(stiffness, bending, friction, gravityStep, clothOffset, contactSlack, boneMargin, unflipDistance, value, slackGravity);
    }

    /**
     * @param value friction
     * @return a copy with that friction
     */
    public RelaxParams withFriction(float value) {
        return new RelaxParams(stiffness, bending, value, gravityStep, clothOffset, contactSlack, boneMargin, unflipDistance, strainLimit, slackGravity);
    }

    /**
     * @param on whether gravity leaves hanging cloth alone ({@link #slackGravity})
     * @return a copy with that
     */
    public RelaxParams withSlackGravity(boolean on) {
        return new RelaxParams(stiffness, bending, friction, gravityStep, clothOffset, contactSlack, boneMargin, unflipDistance, strainLimit, on);
    }
}
