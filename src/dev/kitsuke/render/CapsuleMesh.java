package dev.kitsuke.render;

/**
 * Triangle meshes of capsules (a segment swept by a sphere), to draw bones. Each capsule is a
 * stack of rings from the pole beyond end A, over the cylinder, to the pole beyond end B, with
 * exact normals; triangles run counter-clockwise seen from outside.
 * <ul>
 * <li>{@code pos}, {@code normal}: #V*3</li>
 * <li>{@code tri}: #F*3</li>
 * </ul>
 */
final class CapsuleMesh {
    private static final int SEGMENTS = 20;
    private static final int HALF_RINGS = 6;

    final float[] pos;
    final float[] normal;
    final int[] tri;

    /**
     * @param capsules #B*7: ax, ay, az, bx, by, bz, radius per capsule (metres)
     */
    CapsuleMesh(float[] capsules) {
        int nb = capsules.length / 7, rings = 2 * (HALF_RINGS + 1), perCapsule = rings * SEGMENTS;
        pos = new float[nb * perCapsule * 3];
        normal = new float[pos.length];
        tri = new int[nb * (rings - 1) * SEGMENTS * 6];
        int t = 0;
        for (int b = 0; b < nb; b++) {
            int o = 7 * b, base = b * perCapsule;
            float ax = capsules[o], ay = capsules[o + 1], az = capsules[o + 2], r = capsules[o + 6];
            float ux = capsules[o + 3] - ax, uy = capsules[o + 4] - ay, uz = capsules[o + 5] - az;
            float len = (float) Math.sqrt(ux * ux + uy * uy + uz * uz);
            if (len > 0) {
                ux /= len;
                uy /= len;
                uz /= len;
            } else {
                uy = 1;
            }
            // v, w: an orthonormal pair perpendicular to the axis u, with v x w = u
            float vx, vy, vz;
            if (Math.abs(ux) < 0.9f) {
                vx = 0; vy = uz; vz = -uy;
            } else {
                vx = -uz; vy = 0; vz = ux;
            }
            float vl = (float) Math.sqrt(vx * vx + vy * vy + vz * vz);
            vx /= vl;
            vy /= vl;
            vz /= vl;
            float wx = uy * vz - uz * vy, wy = uz * vx - ux * vz, wz = ux * vy - uy * vx;
            for (int ring = 0; ring < rings; ring++) {
                // rings 0..HALF_RINGS: hemisphere around A from its pole to the equator; then around B
                boolean atB = ring > HALF_RINGS;
                int k = atB ? ring - HALF_RINGS - 1 : ring;
                double phi = atB ? Math.PI / 2 * k / HALF_RINGS : -Math.PI / 2 + Math.PI / 2 * k / HALF_RINGS;
                float along = (float) Math.sin(phi), across = (float) Math.cos(phi);
                float cx = atB ? ax + ux * len : ax, cy = atB ? ay + uy * len : ay, cz = atB ? az + uz * len : az;
                for (int s = 0; s < SEGMENTS; s++) {
                    double theta = 2 * Math.PI * s / SEGMENTS;
                    float c = (float) Math.cos(theta), sn = (float) Math.sin(theta);
                    float nx = along * ux + across * (c * vx + sn * wx);
                    float ny = along * uy + across * (c * vy + sn * wy);
                    float nz = along * uz + across * (c * vz + sn * wz);
                    int v = 3 * (base + ring * SEGMENTS + s);
                    normal[v] = nx;
                    normal[v + 1] = ny;
                    normal[v + 2] = nz;
                    pos[v] = cx + r * nx;
                    pos[v + 1] = cy + r * ny;
                    pos[v + 2] = cz + r * nz;
                }
            }
            for (int ring = 0; ring + 1 < rings; ring++) {
                for (int s = 0; s < SEGMENTS; s++) {
                    int a = base + ring * SEGMENTS + s, bb = base + ring * SEGMENTS + (s + 1) % SEGMENTS;
                    int c = bb + SEGMENTS, d = a + SEGMENTS;
                    // theta grows from v toward w, rings grow along u: a, bb, c is counter-clockwise outside
                    tri[t++] = a;
                    tri[t++] = bb;
                    tri[t++] = c;
                    tri[t++] = a;
                    tri[t++] = c;
                    tri[t++] = d;
                }
            }
        }
    }
}
