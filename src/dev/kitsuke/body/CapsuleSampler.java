package dev.kitsuke.body;

import java.util.ArrayList;
import java.util.List;

/** Points spread over a capsule's surface: rings along the cylinder and over both end caps. */
final class CapsuleSampler {
    private CapsuleSampler() {
    }

    /**
     * @param bone   the capsule
     * @param rings  rings along the cylinder (and on each cap)
     * @param around points per ring
     * @return the points
     */
    static List<float[]> surface(Bone bone, int rings, int around) {
        double dx = bone.bx() - bone.ax(), dy = bone.by() - bone.ay(), dz = bone.bz() - bone.az();
        double len = Math.sqrt(dx * dx + dy * dy + dz * dz);
        double[] w = len > 0 ? new double[] {dx / len, dy / len, dz / len} : new double[] {0, 1, 0};
        // two unit vectors across the axis
        double[] t = Math.abs(w[0]) < 0.9 ? new double[] {1, 0, 0} : new double[] {0, 1, 0};
        double[] u = cross(w, t);
        double lu = Math.sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        for (int k = 0; k < 3; k++) u[k] /= lu;
        double[] v = cross(w, u);
        double r = bone.radius();
        List<float[]> out = new ArrayList<>();
        for (int i = 0; i <= rings; i++) {
            double s = len * i / rings;
            for (int j = 0; j < around; j++) add(out, bone, w, u, v, s, r, 2 * Math.PI * j / around);
        }
        for (int end = 0; end < 2; end++) {
            for (int i = 1; i <= rings; i++) {
                double phi = 0.5 * Math.PI * i / rings;
                double s = end == 0 ? -r * Math.sin(phi) : len + r * Math.sin(phi);
                for (int j = 0; j < around; j++) add(out, bone, w, u, v, s, r * Math.cos(phi), 2 * Math.PI * j / around);
            }
        }
        return out;
    }

    private static void add(List<float[]> out, Bone b, double[] w, double[] u, double[] v, double s, double rad, double a) {
        double c = rad * Math.cos(a), sn = rad * Math.sin(a);
        out.add(new float[] {
            (float) (b.ax() + s * w[0] + c * u[0] + sn * v[0]),
            (float) (b.ay() + s * w[1] + c * u[1] + sn * v[1]),
            (float) (b.az() + s * w[2] + c * u[2] + sn * v[2])});
    }

    private static double[] cross(double[] a, double[] b) {
        return new double[] {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    }
}
