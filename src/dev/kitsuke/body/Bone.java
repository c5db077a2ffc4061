package dev.kitsuke.body;

/**
 * A capsule bone inside the body (PAPER.md A3, Fig. 13): the points within {@link #radius()} of the
 * segment from end a to end b. Immutable; metres.
 */
public final class Bone {
    private final String name;
    private final float ax;
    private final float ay;
    private final float az;
    private final float bx;
    private final float by;
    private final float bz;
    private final float radius;

    /**
     * @param name   the bone's name, e.g. {@code upperarm.L}
     * @param ax     end a
     * @param ay     end a
     * @param az     end a
     * @param bx     end b
     * @param by     end b
     * @param bz     end b
     * @param radius capsule radius, metres
     * @throws IllegalArgumentException when a coordinate is not finite or the radius is not positive
     */
    public Bone(String name, float ax, float ay, float az, float bx, float by, float bz, float radius) {
        for (float f : new float[] {ax, ay, az, bx, by, bz, radius}) {
            if (!Float.isFinite(f)) throw new IllegalArgumentException("bone " + name + ": coordinate " + f + " is not finite");
        }
        if (!(radius > 0)) throw new IllegalArgumentException("bone " + name + ": radius " + radius + " is not positive");
        this.name = name;
        this.ax = ax;
        this.ay = ay;
        this.az = az;
        this.bx = bx;
        this.by = by;
        this.bz = bz;
        this.radius = radius;
    }

    /** @return the name */
    public String name() {
        return name;
    }

    /** @return x of end a */
    public float ax() {
        return ax;
    }

    /** @return y of end a */
    public float ay() {
        return ay;
    }

    /** @return z of end a */
    public float az() {
        return az;
    }

    /** @return x of end b */
    public float bx() {
        return bx;
    }

    /** @return y of end b */
    public float by() {
        return by;
    }

    /** @return z of end b */
    public float bz() {
        return bz;
    }

    /** @return the capsule radius, metres */
    public float radius() {
        return radius;
    }

    /** @return the distance between the ends, metres */
    public float length() {
        float dx = bx - ax, dy = by - ay, dz = bz - az;
        return (float) Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * Distance from a point to the bone's segment (the capsule's surface is where it equals the radius).
     *
     * @param x point
     * @param y point
     * @param z point
     * @return the distance, metres
     */
    public float distanceToAxis(float x, float y, float z) {
        double t = axisParameter(x, y, z);
        double qx = x - (ax + t * (bx - ax)), qy = y - (ay + t * (by - ay)), qz = z - (az + t * (bz - az));
        return (float) Math.sqrt(qx * qx + qy * qy + qz * qz);
    }

    /**
     * The offset of a point from the nearest point of the bone's segment: the direction out of the
     * capsule there, as long as the distance to the axis.
     *
     * @param x    point
     * @param y    point
     * @param z    point
     * @param dest 3 doubles, receives the offset
     * @return dest
     */
    public double[] fromAxis(float x, float y, float z, double[] dest) {
        double t = axisParameter(x, y, z);
        dest[0] = x - (ax + t * (bx - ax));
        dest[1] = y - (ay + t * (by - ay));
        dest[2] = z - (az + t * (bz - az));
        return dest;
    }

    /** Where along the segment, in [0, 1] from a to b, its point nearest to (x, y, z) lies (0 for a point bone). */
    private double axisParameter(float x, float y, float z) {
        double dx = bx - ax, dy = by - ay, dz = bz - az;
        double len2 = dx * dx + dy * dy + dz * dz;
        double t = len2 > 0 ? ((x - ax) * dx + (y - ay) * dy + (z - az) * dz) / len2 : 0;
        return Math.max(0, Math.min(1, t));
    }

    @Override
    public String toString() {
        return "Bone[" + name + ", (" + ax + ", " + ay + ", " + az + ") - (" + bx + ", " + by + ", " + bz + "), r=" + radius + "]";
    }
}
