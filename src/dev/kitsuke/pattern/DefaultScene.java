package dev.kitsuke.pattern;

import java.util.List;

/**
 * The scene Kitsuke opens with: the default body, the default T-shirt ({@link DefaultPatterns#tshirt()})
 * and, for each of its pattern strokes, the body stroke it pairs with, so Wrap works at once.
 * <p>
 * Body strokes are polylines in the body file's coordinates (metres, +Y up, +Z front), measured on
 * {@code models/makehuman-default-apose.obj}: points lie on the body surface to within about 1 cm
 * (on its convex hull across the chest), so a user of them should project them onto the surface.
 * Each runs the same way as its pattern stroke: down the centre front from below the neck, down the
 * centre back, and along the top of each upper arm from the shoulder toward the elbow.
 *
 * @param bodyResource class-path resource of the body mesh
 * @param pattern      the pattern, with its strokes numbered 1..4
 * @param bodyStrokes  body stroke k + 1 at index k: #P*3 packed xyz (do not modify)
 */
public record DefaultScene(String bodyResource, Pattern pattern, List<float[]> bodyStrokes) {
    /** Class-path resource of the default body. */
    public static final String BODY = "models/makehuman-default-apose.obj";

    /** @return the default scene */
    public static DefaultScene create() {
        float[] front = {
            0, 1.32f, 0.071f, 0, 1.28f, 0.094f, 0, 1.24f, 0.115f, 0, 1.20f, 0.131f, 0, 1.16f, 0.131f,
            0, 1.12f, 0.125f, 0, 1.08f, 0.122f, 0, 1.04f, 0.119f, 0, 1.00f, 0.117f, 0, 0.97f, 0.118f};
        float[] back = {
            0, 1.34f, -0.060f, 0, 1.32f, -0.071f, 0, 1.28f, -0.081f, 0, 1.24f, -0.080f, 0, 1.20f, -0.074f,
            0, 1.16f, -0.066f, 0, 1.12f, -0.060f, 0, 1.08f, -0.053f, 0, 1.04f, -0.048f, 0, 1.00f, -0.049f,
            0, 0.97f, -0.053f};
        // top of the upper arm: the arm axis (43 degrees out from vertical) offset 4 cm up-outward
        float[] left = {0.196f, 1.323f, -0.002f, 0.257f, 1.257f, 0.009f, 0.317f, 1.191f, 0.020f};
        float[] right = left.clone();
        for (int i = 0; i < right.length; i += 3) right[i] = -right[i];
        return new DefaultScene(BODY, DefaultPatterns.tshirt(), List.of(front, back, left, right));
    }

    /**
     * The default body with the fitted T-shirt ({@link DefaultPatterns#fittedTshirt()}) and the default
     * scene's strokes.
     *
     * @return the scene
     */
    public static DefaultScene fittedTshirt() {
        return new DefaultScene(BODY, DefaultPatterns.fittedTshirt(), create().bodyStrokes());
    }

    /**
     * The default body with the sleeveless top ({@link DefaultPatterns#sleevelessTop()}): the default
     * scene's centre front and centre back strokes.
     *
     * @return the scene
     */
    public static DefaultScene sleevelessTop() {
        DefaultScene t = create();
        return new DefaultScene(BODY, DefaultPatterns.sleevelessTop(), t.bodyStrokes().subList(0, 2));
    }

    /**
     * The default body with the skirt ({@link DefaultPatterns#skirt()}): strokes down the centre front
     * (over the belly) and the centre back (over the buttocks) from just below the waist, measured on the
     * default body like the T-shirt's.
     *
     * @return the scene
     */
    public static DefaultScene skirt() {
        float[] front = {0, 0.99f, 0.117f, 0, 0.95f, 0.120f, 0, 0.90f, 0.114f, 0, 0.85f, 0.100f};
        float[] back = {0, 0.99f, -0.049f, 0, 0.95f, -0.060f, 0, 0.90f, -0.080f, 0, 0.85f, -0.090f};
        return new DefaultScene(BODY, DefaultPatterns.skirt(), List.of(front, back));
    }
}
