package dev.kitsuke.cloth;

/**
 * The weights of one {@link Relaxer} iteration (PAPER.md A3). Lengths in metres, per iteration.
 *
 * @param stiffness      fraction of the way each vertex moves toward the area-weighted mean of its
 *                       triangles' best-fit rest shapes (shape matching), in [0, 1]; default 0.8
 * @param bending        fraction of the way the two vertices opposite an interior edge rotate about it
 *                       toward a 180° dihedral angle, in [0, 1]; default 0.05 (cloth is soft in bending)
 * @param friction       fraction of a touching vertex's tangential motion removed each iteration, in
 *                       [0, 1]; default 0.5
 * @param gravityStep    distance every free vertex moves toward the ground (-Y) per iteration; default
 *                       0.0002 m (0.2 mm)
 * @param clothOffset    distance kept between the cloth and the body surface; default 0.0025 m (2.5 mm)
 * @param contactSlack   a vertex closer to the body than clothOffset + contactSlack counts as touching
 *                       (friction applies to it); default 0.001 m
 * @param boneMargin     clearance kept around the bone capsules; default 0.0025 m
 * @param unflipDistance triangles whose three vertices lie within this distance of the body have their
 *                       front side turned back outward when it faces the body; default 0.02 m
 */
public record RelaxParams(float stiffness, float bending, float friction, float gravityStep, float clothOffset,
                          float contactSlack, float boneMargin, float unflipDistance) {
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
    }

    private static void unit(String name, float v) {
        if (!(v >= 0 && v <= 1)) throw new IllegalArgumentException(name + " must lie in [0, 1], not " + v);
    }

    private static void length(String name, float v) {
        if (!(v >= 0 && Float.isFinite(v))) throw new IllegalArgumentException(name + " must be a finite length >= 0, not " + v);
    }

    /** @return the documented defaults */
    public static RelaxParams defaults() {
        return new RelaxParams(0.8f, 0.05f, 0.5f, 0.0002f, 0.0025f, 0.001f, 0.0025f, 0.02f);
    }

    /**
     * @param step gravity step per iteration, metres
     * @return a copy with that gravity step
     */
    public RelaxParams withGravityStep(float step) {
        return new RelaxParams(stiffness, bending, friction, step, clothOffset, contactSlack, boneMargin, unflipDistance);
    }

    /**
     * @param value shape-matching stiffness
     * @return a copy with that stiffness
     */
    public RelaxParams withStiffness(float value) {
        return new RelaxParams(value, bending, friction, gravityStep, clothOffset, contactSlack, boneMargin, unflipDistance);
    }

    /**
     * @param value bending weight
     * @return a copy with that bending weight
     */
    public RelaxParams withBending(float value) {
        return new RelaxParams(stiffness, value, friction, gravityStep, clothOffset, contactSlack, boneMargin, unflipDistance);
    }

    /**
     * @param value friction
     * @return a copy with that friction
     */
    public RelaxParams withFriction(float value) {
        return new RelaxParams(stiffness, bending, value, gravityStep, clothOffset, contactSlack, boneMargin, unflipDistance);
    }
}
