package dev.kitsuke.drag;

import dev.kitsuke.cloth.ClothState;

/** Pinning and unpinning cloth vertices by a point (PAPER.md Technique 2: a pinned point does not move). */
public final class Pins {
    private Pins() {
    }

    /**
     * @param pos #V*3 positions
     * @param x   the point, metres
     * @param y   the point
     * @param z   the point
     * @return the vertex nearest to the point (the lowest index among equally near ones), -1 when there is none
     */
    public static int nearestVertex(float[] pos, float x, float y, float z) {
        return nearest(pos, null, x, y, z);
    }

    /** The nearest vertex among those flagged in {@code among} (all when null), -1 when none is. */
    private static int nearest(float[] pos, boolean[] among, float x, float y, float z) {
        int best = -1;
        float bestD2 = Float.POSITIVE_INFINITY;
        for (int v = 0; v < pos.length / 3; v++) {
            if (among != null && !among[v]) continue;
            float dx = pos[3 * v] - x, dy = pos[3 * v + 1] - y, dz = pos[3 * v + 2] - z;
            float d2 = dx * dx + dy * dy + dz * dz;
            if (d2 < bestD2) {
                bestD2 = d2;
                best = v;
            }
        }
        return best;
    }

    /**
     * Pins the cloth vertex nearest to a point.
     *
     * @param s the state
     * @param x the point, metres
     * @param y the point
     * @param z the point
     * @return the vertex pinned
     */
    public static int pin(ClothState s, float x, float y, float z) {
        int v = nearestVertex(s.pos, x, y, z);
        if (v < 0) throw new IllegalArgumentException("the cloth has no vertex");
        s.pinned[v] = true;
        return v;
    }

    /**
     * Unpins the pinned vertex nearest to a point (the cloth around a pin moves, the pin does not, so this
     * finds the pin that was set at the point).
     *
     * @param s the state
     * @param x the point, metres
     * @param y the point
     * @param z the point
     * @return the vertex unpinned, -1 when there was no pin
     */
    public static int unpin(ClothState s, float x, float y, float z) {
        int v = nearest(s.pos, s.pinned, x, y, z);
        if (v >= 0) s.pinned[v] = false;
        return v;
    }

    /**
     * @param pinned #V pins
     * @return how many vertices are pinned
     */
    public static int count(boolean[] pinned) {
        int n = 0;
        for (boolean b : pinned) if (b) n++;
        return n;
    }
}
