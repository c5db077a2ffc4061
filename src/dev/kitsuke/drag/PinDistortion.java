package dev.kitsuke.drag;

import dev.kitsuke.cloth.ClothModel;

/**
 * The distortion next to pins that PAPER.md Fig. 11 judges pin handling by: the edge strain
 * |length / rest length - 1| of the edges with an end within {@code radius} of a pinned vertex (pins'
 * own edges included), measured on the current positions.
 *
 * @param edges      how many edges lie within the radius
 * @param strainMax  their largest strain
 * @param strainMean their mean strain
 */
public record PinDistortion(int edges, double strainMax, double strainMean) {
    /**
     * @param model  the cloth
     * @param pos    #V*3 positions
     * @param pinned #V pins
     * @param radius metres
     * @return the figures (all 0 when no edge is near a pin)
     */
    public static PinDistortion measure(ClothModel model, float[] pos, boolean[] pinned, double radius) {
        int n = model.vertexCount;
        boolean[] near = new boolean[n];
        double r2 = radius * radius;
        for (int p = 0; p < n; p++) {
            if (!pinned[p]) continue;
            for (int v = 0; v < n; v++) {
                double dx = pos[3 * v] - pos[3 * p], dy = pos[3 * v + 1] - pos[3 * p + 1], dz = pos[3 * v + 2] - pos[3 * p + 2];
                if (dx * dx + dy * dy + dz * dz <= r2) near[v] = true;
            }
        }
        int count = 0;
        double max = 0, sum = 0;
        for (int e = 0; e < model.edgeCount(); e++) {
            int a = model.edges[2 * e], b = model.edges[2 * e + 1];
            if (!near[a] && !near[b]) continue;
            double dx = pos[3 * a] - pos[3 * b], dy = pos[3 * a + 1] - pos[3 * b + 1], dz = pos[3 * a + 2] - pos[3 * b + 2];
            double s = Math.abs(Math.sqrt(dx * dx + dy * dy + dz * dz) / model.restLength[e] - 1);
            max = Math.max(max, s);
            sum += s;
            count++;
        }
        return new PinDistortion(count, max, count > 0 ? sum / count : 0);
    }
}
