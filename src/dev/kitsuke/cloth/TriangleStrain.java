package dev.kitsuke.cloth;

/**
 * Strain of each cloth triangle, for a strain map: how far the triangle is from its rest shape.
 * Edge strain is the largest |length / rest length - 1| of its three edges (the figure
 * {@link ClothQuality} bounds per edge); area strain is |area / rest area - 1|. A triangle with a
 * non-finite corner gets {@code NaN}.
 */
public final class TriangleStrain {
    private TriangleStrain() {
    }

    /**
     * @param model the cloth
     * @param pos   #V*3 positions
     * @param dest  #F, receives each triangle's edge strain
     * @return dest
     */
    public static float[] edge(ClothModel model, float[] pos, float[] dest) {
        int[] tri = model.tri;
        float[] uv = model.restUv;
        for (int f = 0; f < model.triangleCount(); f++) {
            float worst = 0;
            for (int k = 0; k < 3; k++) {
                int a = tri[3 * f + k], b = tri[3 * f + (k + 1) % 3];
                int i = 6 * f + 2 * k, j = 6 * f + 2 * ((k + 1) % 3);
                double rest = Math.hypot(uv[j] - uv[i], uv[j + 1] - uv[i + 1]);
                double dx = pos[3 * b] - pos[3 * a], dy = pos[3 * b + 1] - pos[3 * a + 1], dz = pos[3 * b + 2] - pos[3 * a + 2];
                double s = Math.abs(Math.sqrt(dx * dx + dy * dy + dz * dz) / rest - 1);
                // NaN wins: a broken corner must show
                worst = Double.isNaN(s) ? Float.NaN : Math.max(worst, (float) s);
                if (Float.isNaN(worst)) break;
            }
            dest[f] = worst;
        }
        return dest;
    }

    /**
     * @param model the cloth
     * @param pos   #V*3 positions
     * @param dest  #F, receives each triangle's area strain
     * @return dest
     */
    public static float[] area(ClothModel model, float[] pos, float[] dest) {
        int[] tri = model.tri;
        for (int f = 0; f < model.triangleCount(); f++) {
            int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], c = 3 * tri[3 * f + 2];
            double ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
            double vx = pos[c] - pos[a], vy = pos[c + 1] - pos[a + 1], vz = pos[c + 2] - pos[a + 2];
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            double area = 0.5 * Math.sqrt(nx * nx + ny * ny + nz * nz);
            dest[f] = (float) Math.abs(area / model.restArea[f] - 1);
        }
        return dest;
    }
}
