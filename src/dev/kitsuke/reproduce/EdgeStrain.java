package dev.kitsuke.reproduce;

import dev.kitsuke.cloth.ClothModel;

/** Edge strain |l / l0 - 1| gathered per vertex, for strain pictures. */
final class EdgeStrain {
    private EdgeStrain() {
    }

    /**
     * @param m   the cloth
     * @param pos #V*3 positions
     * @return #V the largest strain of each vertex's edges
     */
    static double[] perVertex(ClothModel m, float[] pos) {
        double[] s = new double[m.vertexCount];
        for (int e = 0; e < m.edgeCount(); e++) {
            int a = m.edges[2 * e], b = m.edges[2 * e + 1];
            double dx = pos[3 * a] - pos[3 * b], dy = pos[3 * a + 1] - pos[3 * b + 1], dz = pos[3 * a + 2] - pos[3 * b + 2];
            double strain = Math.abs(Math.sqrt(dx * dx + dy * dy + dz * dz) / m.restLength[e] - 1);
            s[a] = Math.max(s[a], strain);
            s[b] = Math.max(s[b], strain);
        }
        return s;
    }
}
