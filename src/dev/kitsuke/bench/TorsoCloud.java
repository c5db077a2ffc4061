package dev.kitsuke.bench;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.RayHits;
import java.util.SplittableRandom;

/**
 * A moving cloud of points shaped like a shirt around a body's torso, for the tracker benchmark and
 * its agreement figure. Points lie 2 to 15 mm outside the torso (found by rays from the torso's axis
 * outward), and each frame the whole cloud turns about the vertical axis and slides up a little,
 * as cloth does when dragged along the body.
 */
public final class TorsoCloud {
    /** Turn per frame about the vertical axis, radians (0.25 degrees). */
    public static final double TURN = Math.toRadians(0.25);
    /** Upward slide per frame, metres. */
    public static final double SLIDE = 0.001;

    private final float[][] frames;

    private TorsoCloud(float[][] frames) {
        this.frames = frames;
    }

    /**
     * @param body   the body (standing, +Y up)
     * @param points number of points
     * @param count  number of frames
     * @param seed   random seed (the same seed gives the same cloud)
     * @return the cloud
     */
    public static TorsoCloud around(Body body, int points, int count, long seed) {
        float[] b = body.bounds(new float[6]);
        float h = b[4] - b[1];
        SplittableRandom rnd = new SplittableRandom(seed);
        RayHits hits = new RayHits();
        float[] base = new float[3 * points];
        // the torso's axis: x = 0, z midway between the front and the back at chest height
        body.raycast(0, b[1] + 0.65f * h, b[5] + 1, 0, 0, -1, hits);
        float axisZ = 0.5f * (hits.z(0) + hits.z(hits.count() - 1));
        // a grid of rows around the torso, in order like the vertices of a meshed shirt
        int cols = Math.max(1, (int) Math.round(Math.sqrt(points * 2.0)));
        for (int i = 0; i < points; i++) {
            int row = i / cols, col = i % cols, rows = (points + cols - 1) / cols;
            double angle = 2 * Math.PI * (col + rnd.nextDouble(-0.3, 0.3)) / cols;
            float y = b[1] + (float) (0.56 + 0.16 * (row + rnd.nextDouble(-0.3, 0.3)) / rows) * h;
            float dx = (float) Math.sin(angle), dz = (float) Math.cos(angle);
            int n = body.raycast(0, y, axisZ, dx, 0, dz, hits);
            // the torso's surface: the first hit where the ray leaves the body
            int out = -1;
            for (int k = 0; k < n && out < 0; k++) if (!hits.entering(k)) out = k;
            if (out < 0) throw new IllegalArgumentException("no torso around the body's axis at height " + y);
            float t = hits.t(out) + (float) rnd.nextDouble(0.002, 0.015);
            base[3 * i] = t * dx;
            base[3 * i + 1] = y;
            base[3 * i + 2] = axisZ + t * dz;
        }
        float[][] frames = new float[count][3 * points];
        for (int f = 0; f < count; f++) {
            double c = Math.cos(TURN * f), s = Math.sin(TURN * f);
            for (int i = 0; i < points; i++) {
                double x = base[3 * i], z = base[3 * i + 2] - axisZ;
                frames[f][3 * i] = (float) (c * x + s * z);
                frames[f][3 * i + 1] = (float) (base[3 * i + 1] + SLIDE * f);
                frames[f][3 * i + 2] = (float) (axisZ - s * x + c * z);
            }
        }
        return new TorsoCloud(frames);
    }

    /** @return the number of frames */
    public int frameCount() {
        return frames.length;
    }

    /** @return the number of points */
    public int pointCount() {
        return frames[0].length / 3;
    }

    /**
     * The positions at a step of a back-and-forth run over the frames (0, 1, .., last, last-1, .., 1,
     * 0, 1, ..), so each step moves the cloud by one frame.
     *
     * @param step any step number, from 0
     * @return #points*3 positions (shared: do not modify)
     */
    public float[] at(long step) {
        int period = Math.max(1, 2 * (frames.length - 1));
        int k = (int) (step % period);
        return frames[k < frames.length ? k : period - k];
    }
}
