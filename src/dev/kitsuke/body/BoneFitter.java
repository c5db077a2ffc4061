package dev.kitsuke.body;

import dev.kitsuke.io.BadInputException;
import java.util.ArrayList;
import java.util.List;

/**
 * Fits 10 capsule bones to a humanoid standing in A- or T-pose (+Y up, +Z front, the body's left at
 * +X): spine, neck, upper arms, forearms, thighs, shins. Joints come from cross-sections: the legs'
 * section centroids (horizontal cuts), the arms' (cuts across the line from the shoulder to the
 * fingertips), and the midline's front-to-back middle for spine and neck (rays along z). Heights
 * follow human proportions (Drillis and Contini: knee at 0.285 of the height, crotch about 0.47,
 * shoulder 0.82; upper arm, forearm and hand 0.186, 0.146 and 0.108). Each radius is
 * {@link #FILL} of the smallest distance from the bone's axis to the surface, so the capsule lies
 * inside the body with room to spare; a final check samples the capsule's surface.
 */
final class BoneFitter {
    /** Capsule radius as a fraction of the room around its axis. */
    static final double FILL = 0.7;
    /** At its ends a capsule fills at most this fraction of the room around its axis. */
    static final double END_FILL = 0.85;
    private static final double SAMPLES_PER_METRE = 400;

    private final Body body;
    private final int shell;
    private final double y0;
    private final double h;

    private BoneFitter(Body body) {
        this.body = body;
        int[] count = new int[body.shellCount()];
        for (int f = 0; f < body.mesh().triangleCount(); f++) count[body.shellOf(f)]++;
        int s = 0;
        for (int c = 1; c < count.length; c++) if (count[c] > count[s]) s = c;
        shell = s;
        float[] b = body.bounds(new float[6]);
        y0 = b[1];
        h = b[4] - b[1];
    }

    static BoneSet fit(Body body) {
        return new BoneFitter(body).fit();
    }

    private BoneSet fit() {
        List<Bone> bones = new ArrayList<>();
        double[] pelvis = midline(0.53), chest = midline(0.80), neckTop = midline(0.86);
        bones.add(capsule("spine", pelvis, chest));
        bones.add(capsule("neck", chest, neckTop));
        for (int side : new int[] {1, -1}) {
            String tag = side > 0 ? ".L" : ".R";
            double[][] arm = arm(side);
            bones.add(capsule("upperarm" + tag, arm[0], arm[1]));
            bones.add(capsule("forearm" + tag, arm[1], arm[2]));
        }
        for (int side : new int[] {1, -1}) {
            String tag = side > 0 ? ".L" : ".R";
            double[] thighLow = leg(side, 0.42), knee = leg(side, 0.285), ankle = leg(side, 0.07), thighMid = leg(side, 0.34);
            // the hip joint lies on the thigh's line, extended up past the crotch
            double[] hip = along(thighMid, thighLow, (0.51 - 0.34) / (0.42 - 0.34));
            bones.add(capsule("thigh" + tag, hip, knee));
            bones.add(capsule("shin" + tag, knee, ankle));
        }
        return new BoneSet(bones);
    }

    /** The front-to-back middle of the body at x = 0, at a fraction of the height. */
    private double[] midline(double fraction) {
        double y = y0 + fraction * h;
        RayHits hits = new RayHits();
        int n = body.raycast(0, (float) y, 10, 0, 0, -1, hits);
        // the longest run inside along the ray is the trunk (not a lip or a pocket)
        double best = -1, mid = Double.NaN;
        for (int i = 0; i + 1 < n; i++) {
            if (!hits.entering(i) || hits.entering(i + 1)) continue;
            double len = hits.t(i + 1) - hits.t(i);
            if (len > best) {
                best = len;
                mid = 0.5 * (hits.z(i) + hits.z(i + 1));
            }
        }
        if (!(best > 0)) throw notHumanoid("no trunk on the midline at " + Math.round(fraction * 100) + "% of the height");
        return new double[] {0, y, mid};
    }

    /** Centroid of one leg's horizontal section at a fraction of the height. */
    private double[] leg(int side, double fraction) {
        double y = y0 + fraction * h;
        Slicer.Section best = null;
        for (Slicer.Section s : Slicer.slice(body, shell, 0, y, 0, 0, 1, 0)) {
            if (s.spansMidline() || s.cx * side <= 0 || s.perimeter < 0.05 * h) continue;
            // the leg is the section nearest the midline on its side (a hand hangs farther out)
            if (best == null || Math.abs(s.cx) < Math.abs(best.cx)) best = s;
        }
        if (best == null) throw notHumanoid("no " + (side > 0 ? "left" : "right") + " leg at " + Math.round(fraction * 100) + "% of the height");
        return new double[] {best.cx, best.cy, best.cz};
    }

    /** Shoulder, elbow and wrist of one arm, from sections across the shoulder-to-fingertip line. */
    private double[][] arm(int side) {
        float[] p = body.mesh().pos;
        int tip = -1;
        for (int f = 0; f < body.mesh().triangleCount(); f++) {
            if (body.shellOf(f) != shell) continue;
            for (int k = 0; k < 3; k++) {
                int v = body.mesh().tri[3 * f + k];
                if (tip < 0 || p[3 * v] * side > p[3 * tip] * side) tip = v;
            }
        }
        double[] chest = midline(0.80);
        double[] s0 = {side * 0.10 * h, y0 + 0.81 * h, chest[2]};
        double[] f = {p[3 * tip], p[3 * tip + 1], p[3 * tip + 2]};
        double len = dist(s0, f);
        if (!(len > 0.2 * h)) throw notHumanoid("no " + (side > 0 ? "left" : "right") + " arm reaching out from the shoulder");
        double[] u = {(f[0] - s0[0]) / len, (f[1] - s0[1]) / len, (f[2] - s0[2]) / len};
        double[] root = armSection(s0, u, 0.22 * len, side), elbow = armSection(s0, u, 0.42 * len, side),
                wrist = armSection(s0, u, 0.72 * len, side);
        // the shoulder joint: on the upper arm's line, back inside the shoulder
        double[] shoulder = along(elbow, root, (0.42 - 0.08) / (0.42 - 0.22));
        return new double[][] {shoulder, elbow, wrist};
    }

    private double[] armSection(double[] s0, double[] u, double s, int side) {
        double ox = s0[0] + s * u[0], oy = s0[1] + s * u[1], oz = s0[2] + s * u[2];
        Slicer.Section best = null;
        double bestD = Double.POSITIVE_INFINITY;
        for (Slicer.Section c : Slicer.slice(body, shell, ox, oy, oz, u[0], u[1], u[2])) {
            if (c.spansMidline() || c.cx * side <= 0 || c.perimeter < 0.04 * h) continue;
            double d = Math.sqrt(sq(c.cx - ox) + sq(c.cy - oy) + sq(c.cz - oz));
            if (d < bestD) {
                bestD = d;
                best = c;
            }
        }
        if (best == null || bestD > 0.1 * h) throw notHumanoid("no " + (side > 0 ? "left" : "right") + " arm section");
        return new double[] {best.cx, best.cy, best.cz};
    }

    /**
     * A capsule along a to b: its radius is {@link #FILL} of the smallest room around the middle half
     * of the axis; then each end is drawn in until the room there is at least the radius over
     * {@link #END_FILL}, so narrow joints (knee, ankle, wrist) do not make the whole bone thin.
     */
    private Bone capsule(String name, double[] a, double[] b) {
        SurfacePoint s = new SurfacePoint();
        int n = Math.max(16, (int) Math.ceil(dist(a, b) * SAMPLES_PER_METRE));
        double half = 0.5 * dist(a, b) / n;
        double[] room = new double[n + 1];
        for (int i = 0; i <= n; i++) {
            double[] q = along(a, b, (double) i / n);
            float x = (float) q[0], y = (float) q[1], z = (float) q[2];
            // between samples the distance to the surface can drop by half a step at most
            room[i] = body.inside(x, y, z) ? body.nearest(x, y, z, s).distance - half : -1;
        }
        int lo = n / 4, hi = n - n / 4;
        double min = Double.POSITIVE_INFINITY;
        for (int i = lo; i <= hi; i++) min = Math.min(min, room[i]);
        if (!(min > 0)) throw notHumanoid("the " + name + " bone's middle is not inside the body");
        double r = FILL * min, need = r / END_FILL;
        int ia = lo, ib = hi;
        while (ia > 0 && room[ia - 1] >= need) ia--;
        while (ib < n && room[ib + 1] >= need) ib++;
        double[] pa = along(a, b, (double) ia / n), pb = along(a, b, (double) ib / n);
        float fr = (float) r;
        for (int k = 0; k < 20 && !surfaceInside(pa, pb, fr); k++) fr *= 0.8f;
        return new Bone(name, (float) pa[0], (float) pa[1], (float) pa[2], (float) pb[0], (float) pb[1], (float) pb[2], fr);
    }

    /** Whether sample points over the capsule's surface all lie inside the body. */
    private boolean surfaceInside(double[] a, double[] b, float r) {
        Bone bone = new Bone("check", (float) a[0], (float) a[1], (float) a[2], (float) b[0], (float) b[1], (float) b[2], r);
        for (float[] q : CapsuleSampler.surface(bone, 12, 16)) {
            if (!body.inside(q[0], q[1], q[2])) return false;
        }
        return true;
    }

    private static double[] along(double[] a, double[] b, double t) {
        return new double[] {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
    }

    private static double dist(double[] a, double[] b) {
        return Math.sqrt(sq(a[0] - b[0]) + sq(a[1] - b[1]) + sq(a[2] - b[2]));
    }

    private static double sq(double x) {
        return x * x;
    }

    private static BadInputException notHumanoid(String why) {
        return new BadInputException("body", "cannot fit bones (" + why + "); the fit needs a standing humanoid in A- or "
                + "T-pose, +Y up, +Z front: give a bones sidecar instead");
    }
}
