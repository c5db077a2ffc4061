package dev.kitsuke.reproduce;

/**
 * How finely the figures are computed.
 *
 * @param edgeLength       cloth edge length of the garments, metres
 * @param coarseEdgeLength edge length of the coarse garments of Fig. 13 and 14 (the failures those
 *                         figures show are those of edges long against the arms and the curvature), metres
 * @param relaxIterations  relaxation iterations after each wrap
 * @param dragMoves        mouse events a drag is split into
 * @param trackingSteps    steps of the moving point cloud of Fig. 12
 * @param width            picture width, pixels
 * @param height           picture height, pixels
 */
public record ReproduceSettings(double edgeLength, double coarseEdgeLength, int relaxIterations, int dragMoves, int trackingSteps,
                                int width, int height) {
    /** @return the settings of {@code kitsuke reproduce}: 1 cm garments, 3.5 cm coarse ones, 200 iterations */
    public static ReproduceSettings full() {
        return new ReproduceSettings(0.01, 0.035, 200, 20, 60, 480, 600);
    }

    /** @return quick settings for tests: 2.5 cm garments, 3.5 cm coarse ones, 40 iterations, small pictures */
    public static ReproduceSettings quick() {
        return new ReproduceSettings(0.025, 0.035, 40, 8, 4, 160, 200);
    }
}
