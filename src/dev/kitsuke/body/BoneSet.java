package dev.kitsuke.body;

import dev.kitsuke.io.BadInputException;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * The capsule bones of a body (PAPER.md A3, Fig. 13) and the push-out of cloth points and edges
 * that sink into them, which stops cloth edges passing through thin parts (neck, arms) where
 * vertex-level collision alone fails. Immutable.
 * <p>
 * Array shapes: {@code pos} #n*3 packed xyz (metres), {@code edges} #E*2 vertex pairs,
 * {@code pinned} #n or null.
 */
public final class BoneSet {
    private static final BoneSet NONE = new BoneSet(List.of());

    private final List<Bone> bones;
    /** #B*7: a xyz, b - a xyz, radius. */
    private final float[] seg;
    /** #B*6: each capsule's bounds, min xyz then max xyz (radius included, margin not). */
    private final float[] box;

    /**
     * @param bones the bones, in order
     */
    public BoneSet(List<Bone> bones) {
        this.bones = List.copyOf(bones);
        seg = new float[7 * this.bones.size()];
        for (int i = 0; i < this.bones.size(); i++) {
            Bone b = this.bones.get(i);
            float[] s = {b.ax(), b.ay(), b.az(), b.bx() - b.ax(), b.by() - b.ay(), b.bz() - b.az(), b.radius()};
            System.arraycopy(s, 0, seg, 7 * i, 7);
        }
        box = new float[6 * this.bones.size()];
        for (int i = 0; i < this.bones.size(); i++) {
            Bone b = this.bones.get(i);
            box[6 * i] = Math.min(b.ax(), b.bx()) - b.radius();
            box[6 * i + 1] = Math.min(b.ay(), b.by()) - b.radius();
            box[6 * i + 2] = Math.min(b.az(), b.bz()) - b.radius();
            box[6 * i + 3] = Math.max(b.ax(), b.bx()) + b.radius();
            box[6 * i + 4] = Math.max(b.ay(), b.by()) + b.radius();
            box[6 * i + 5] = Math.max(b.az(), b.bz()) + b.radius();
        }
    }

    /** Whether the box spanned by points p and q (pos offsets), grown by margin, misses capsule b's box: a cheap early out. */
    private boolean misses(float[] pos, int p, int q, int b, float margin) {
        int o = 6 * (b / 7);
        for (int k = 0; k < 3; k++) {
            float lo = Math.min(pos[p + k], pos[q + k]) - margin, hi = Math.max(pos[p + k], pos[q + k]) + margin;
            if (hi < box[o + k] || lo > box[o + 3 + k]) return true;
        }
        return false;
    }

    /**
     * Reads a sidecar file ({@code models/<name>.bones.json}).
     *
     * @param sidecarJson the file
     * @return the bones
     * @throws dev.kitsuke.io.BadInputException when the file is missing, not JSON, or holds a bad bone
     */
    public static BoneSet load(Path sidecarJson) {
        return BoneSidecar.read(sidecarJson);
    }

    /**
     * Writes the sidecar file atomically.
     *
     * @param sidecarJson the file
     * @throws IOException when it cannot be written
     */
    public void save(Path sidecarJson) throws IOException {
        BoneSidecar.write(this, sidecarJson);
    }

    /**
     * Fits bones to a humanoid in A- or T-pose (+Y up, +Z front, left at +X): spine, neck, upper arms,
     * forearms, thighs, shins, each inside the body.
     *
     * @param body the body
     * @return the 10 bones
     * @throws dev.kitsuke.io.BadInputException when the body does not look like a standing humanoid
     */
    public static BoneSet fit(Body body) {
        return BoneFitter.fit(body);
    }

    /**
     * The sidecar path for a body file: {@code name.obj} gives {@code name.bones.json} beside it.
     *
     * @param bodyFile the body's OBJ
     * @return the sidecar path (which may not exist)
     */
    public static Path sidecarFor(Path bodyFile) {
        return BoneSidecar.beside(bodyFile);
    }

    /**
     * The bones for a body file: its sidecar when there is one, else a fit (with a warning), else none
     * (with a warning saying why the fit failed).
     *
     * @param bodyFile the body's OBJ
     * @param body     the body loaded from it
     * @param warnings receives what was done
     * @return the bones
     * @throws dev.kitsuke.io.BadInputException when the sidecar exists but is bad
     */
    public static BoneSet loadOrFit(Path bodyFile, Body body, List<String> warnings) {
        Path sidecar = sidecarFor(bodyFile);
        if (Files.exists(sidecar)) return load(sidecar);
        try {
            BoneSet fitted = fit(body);
            warnings.add(bodyFile + ": no bones sidecar " + sidecar.getFileName() + "; fitted " + fitted.bones().size() + " bones");
            return fitted;
        } catch (BadInputException e) {
            warnings.add(bodyFile + ": " + e.reason() + "; going on without bones");
            return none();
        }
    }

    /** @return the empty set */
    public static BoneSet none() {
        return NONE;
    }

    /** @return the bones, in order (unmodifiable) */
    public List<Bone> bones() {
        return bones;
    }

    /**
     * Pushes points out of every capsule to at least radius + margin from its axis.
     *
     * @param pos    #n*3 positions, updated
     * @param n      number of points
     * @param margin extra distance beyond the radius, metres
     * @param pinned #n, true for points not to move; may be null
     * @return how many points moved
     */
    public int pushPointsOut(float[] pos, int n, float margin, boolean[] pinned) {
        int moved = 0;
        for (int i = 0; i < n; i++) {
            if (pinned != null && pinned[i]) continue;
            boolean any = false;
            for (int b = 0; b < seg.length; b += 7) {
                if (misses(pos, 3 * i, 3 * i, b, margin)) continue;
                double px = pos[3 * i], py = pos[3 * i + 1], pz = pos[3 * i + 2];
                double dx = seg[b + 3], dy = seg[b + 4], dz = seg[b + 5], reach = seg[b + 6] + margin;
                double len2 = dx * dx + dy * dy + dz * dz;
                double t = len2 > 0 ? ((px - seg[b]) * dx + (py - seg[b + 1]) * dy + (pz - seg[b + 2]) * dz) / len2 : 0;
                t = Math.max(0, Math.min(1, t));
                double qx = seg[b] + t * dx, qy = seg[b + 1] + t * dy, qz = seg[b + 2] + t * dz;
                double ox = px - qx, oy = py - qy, oz = pz - qz;
                double d = Math.sqrt(ox * ox + oy * oy + oz * oz);
                if (d >= reach) continue;
                double ux, uy, uz;
                if (d > 1e-9) {
                    ux = ox / d;
                    uy = oy / d;
                    uz = oz / d;
                } else {
                    // on the axis: out along the world axis least aligned with the bone, made perpendicular
                    int k = perpendicularAxis(dx, dy, dz);
                    ux = k == 0 ? 1 : 0;
                    uy = k == 1 ? 1 : 0;
                    uz = k == 2 ? 1 : 0;
                    double along = len2 > 0 ? (ux * dx + uy * dy + uz * dz) / len2 : 0;
                    ux -= along * dx;
                    uy -= along * dy;
                    uz -= along * dz;
                    double l = Math.sqrt(ux * ux + uy * uy + uz * uz);
                    ux /= l;
                    uy /= l;
                    uz /= l;
                }
                pos[3 * i] = (float) (qx + ux * reach);
                pos[3 * i + 1] = (float) (qy + uy * reach);
                pos[3 * i + 2] = (float) (qz + uz * reach);
                any = true;
            }
            if (any) moved++;
        }
        return moved;
    }

    /**
     * Pushes cloth edges that pass through a capsule out of it: the edge's nearest point to the axis
     * goes to radius + margin, both ends moving alike (a pinned end stays and the other moves more).
     *
     * @param pos    #n*3 positions, updated
     * @param edges  #E*2 vertex pairs
     * @param ne     number of edges
     * @param margin extra distance beyond the radius, metres
     * @param pinned #n, true for points not to move; may be null
     * @return how many edges moved
     */
    public int pushEdgesOut(float[] pos, int[] edges, int ne, float margin, boolean[] pinned) {
        return pushEdgesOut(pos, edges, null, ne, margin, pinned);
    }

    /**
     * {@link #pushEdgesOut(float[], int[], int, float, boolean[])} testing each edge only against the
     * bones its mask names (bit b for bone b, in bone order; -1 for every bone, as with more than 32 bones).
     *
     * @param pos    #n*3 positions, updated
     * @param edges  #E*2 vertex pairs
     * @param masks  #E bones to test per edge, or null for every bone
     * @param ne     number of edges
     * @param margin extra distance beyond the radius, metres
     * @param pinned #n, true for points not to move; may be null
     * @return how many edges moved
     */
    public int pushEdgesOut(float[] pos, int[] edges, int[] masks, int ne, float margin, boolean[] pinned) {
        int moved = 0;
        for (int e = 0; e < ne; e++) {
            int i = edges[2 * e], j = edges[2 * e + 1];
            boolean pi = pinned != null && pinned[i], pj = pinned != null && pinned[j];
            if (pi && pj) continue;
            int mask = masks == null ? -1 : masks[e];
            boolean any = false;
            if (mask == -1) {
                for (int b = 0; b < seg.length; b += 7) any |= edgeOut(pos, 3 * i, 3 * j, b, margin, pi, pj);
            } else {
                for (int m = mask; m != 0; m &= m - 1) any |= edgeOut(pos, 3 * i, 3 * j, 7 * Integer.numberOfTrailingZeros(m), margin, pi, pj);
            }
            if (any) moved++;
        }
        return moved;
    }

    /** Pushes edge (p, q) out of bone b when it passes through it; whether it did. */
    private boolean edgeOut(float[] pos, int p, int q, int b, float margin, boolean pinP, boolean pinQ) {
        return !misses(pos, p, q, b, margin) && edgeBone(pos, p, q, b, margin, pinP, pinQ, true);
    }

    /**
     * Number of edges that pass through a capsule (closer than its radius to its axis): a quality figure.
     *
     * @param pos   #n*3 positions
     * @param edges #E*2 vertex pairs
     * @param ne    number of edges
     * @return the count
     */
    public int countEdgesThrough(float[] pos, int[] edges, int ne) {
        int count = 0;
        for (int e = 0; e < ne; e++) {
            for (int b = 0; b < seg.length; b += 7) {
                if (misses(pos, 3 * edges[2 * e], 3 * edges[2 * e + 1], b, 0)) continue;
                if (edgeBone(pos, 3 * edges[2 * e], 3 * edges[2 * e + 1], b, 0, false, false, false)) {
                    count++;
                    break;
                }
            }
        }
        return count;
    }

    /**
     * Whether edge (p, q) comes nearer than radius + margin to bone b's axis; with {@code apply}, moves
     * the edge out (closest points of two segments: Ericson, Real-Time Collision Detection 5.1.9).
     */
    private boolean edgeBone(float[] pos, int p, int q, int b, float margin, boolean pinP, boolean pinQ, boolean apply) {
        double d1x = pos[q] - pos[p], d1y = pos[q + 1] - pos[p + 1], d1z = pos[q + 2] - pos[p + 2];
        double d2x = seg[b + 3], d2y = seg[b + 4], d2z = seg[b + 5];
        double rx = pos[p] - seg[b], ry = pos[p + 1] - seg[b + 1], rz = pos[p + 2] - seg[b + 2];
        double a = d1x * d1x + d1y * d1y + d1z * d1z, e = d2x * d2x + d2y * d2y + d2z * d2z;
        double f = d2x * rx + d2y * ry + d2z * rz, c = d1x * rx + d1y * ry + d1z * rz;
        double s, t;
        if (a <= 1e-18 && e <= 1e-18) {
            s = 0;
            t = 0;
        } else if (a <= 1e-18) {
            s = 0;
            t = clamp(f / e);
        } else if (e <= 1e-18) {
            t = 0;
            s = clamp(-c / a);
        } else {
            double bb = d1x * d2x + d1y * d2y + d1z * d2z, denom = a * e - bb * bb;
            s = denom > 0 ? clamp((bb * f - c * e) / denom) : 0;
            t = (bb * s + f) / e;
            if (t < 0) {
                t = 0;
                s = clamp(-c / a);
            } else if (t > 1) {
                t = 1;
                s = clamp((bb - c) / a);
            }
        }
        double ox = rx + s * d1x - t * d2x, oy = ry + s * d1y - t * d2y, oz = rz + s * d1z - t * d2z;
        double d = Math.sqrt(ox * ox + oy * oy + oz * oz), reach = seg[b + 6] + margin;
        if (!(d < reach)) return false;
        if (!apply) return true;
        if (d > 1e-9) {
            ox /= d;
            oy /= d;
            oz /= d;
        } else {
            // the edge meets the axis: out across both of them
            ox = d1y * d2z - d1z * d2y;
            oy = d1z * d2x - d1x * d2z;
            oz = d1x * d2y - d1y * d2x;
            double l = Math.sqrt(ox * ox + oy * oy + oz * oz);
            if (!(l > 1e-12)) {
                int k = perpendicularAxis(d2x, d2y, d2z);
                ox = k == 0 ? 1 : 0;
                oy = k == 1 ? 1 : 0;
                oz = k == 2 ? 1 : 0;
                l = 1;
            }
            ox /= l;
            oy /= l;
            oz /= l;
        }
        double deficit = reach - d;
        // a pinned end stays; the free one moves more, by its weight at the nearest point (bounded)
        double mp = pinQ ? deficit / Math.max(1 - s, 0.25) : deficit;
        double mq = pinP ? deficit / Math.max(s, 0.25) : deficit;
        if (!pinP) shift(pos, p, ox, oy, oz, mp);
        if (!pinQ) shift(pos, q, ox, oy, oz, mq);
        return true;
    }

    private static double clamp(double x) {
        return x < 0 ? 0 : x > 1 ? 1 : x;
    }

    /** The world axis least aligned with direction d. */
    private static int perpendicularAxis(double dx, double dy, double dz) {
        double ax = Math.abs(dx), ay = Math.abs(dy), az = Math.abs(dz);
        return ax <= ay && ax <= az ? 0 : ay <= az ? 1 : 2;
    }

    private static void shift(float[] pos, int o, double ux, double uy, double uz, double amount) {
        pos[o] += (float) (ux * amount);
        pos[o + 1] += (float) (uy * amount);
        pos[o + 2] += (float) (uz * amount);
    }
}
