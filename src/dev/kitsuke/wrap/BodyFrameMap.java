package dev.kitsuke.wrap;

import dev.kitsuke.body.Body;

/**
 * Takes points from one body's frame into another's, for a garment or strokes moved onto a body opened
 * in place of theirs (the same pose assumed): scaled by the ratio of the heights, about the feet, and
 * centred in x and z.
 */
public final class BodyFrameMap {
    private final float scale, fromX, fromZ, fromFeet, toX, toZ, toFeet;

    private BodyFrameMap(float[] a, float[] b) {
        float height = a[4] - a[1];
        scale = height > 0 ? (b[4] - b[1]) / height : 1;
        fromX = (a[0] + a[3]) / 2;
        fromZ = (a[2] + a[5]) / 2;
        fromFeet = a[1];
        toX = (b[0] + b[3]) / 2;
        toZ = (b[2] + b[5]) / 2;
        toFeet = b[1];
    }

    /**
     * @param from the body the points are on
     * @param to   the body they go to
     * @return the map between their frames
     */
    public static BodyFrameMap between(Body from, Body to) {
        return new BodyFrameMap(from.bounds(new float[6]), to.bounds(new float[6]));
    }

    /**
     * @param x    a point on or near the first body
     * @param y    its y
     * @param z    its z
     * @param dest 3 floats, receives the point in the second body's frame
     * @return dest
     */
    public float[] apply(float x, float y, float z, float[] dest) {
        dest[0] = toX + (x - fromX) * scale;
        dest[1] = toFeet + (y - fromFeet) * scale;
        dest[2] = toZ + (z - fromZ) * scale;
        return dest;
    }
}
