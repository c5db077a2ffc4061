package dev.kitsuke.project;

/**
 * Where the 3D view's camera looks from: the point it turns about, its orientation and its distance.
 * Immutable; metres.
 *
 * @param tx       target x (the point the view turns about)
 * @param ty       target y
 * @param tz       target z
 * @param qx       orientation quaternion x (world to view rotation)
 * @param qy       orientation quaternion y
 * @param qz       orientation quaternion z
 * @param qw       orientation quaternion w
 * @param distance distance from the target to the eye
 * @param fitted   whether the distance follows the window's shape to frame the whole body
 */
public record CameraPose(float tx, float ty, float tz, float qx, float qy, float qz, float qw, float distance, boolean fitted) {
    /**
     * @throws IllegalArgumentException when a value is not finite, the distance is not positive or the
     *                                  quaternion is far from unit length
     */
    public CameraPose {
        for (float f : new float[] {tx, ty, tz, qx, qy, qz, qw, distance}) {
            if (!Float.isFinite(f)) throw new IllegalArgumentException("camera values must be finite");
        }
        if (!(distance > 0)) throw new IllegalArgumentException("camera distance must be positive");
        double n = Math.sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
        if (Math.abs(n - 1) > 1e-3) throw new IllegalArgumentException("camera orientation must be a unit quaternion (length " + n + ")");
    }

    /**
     * @param pose 9 floats as {@link #toArray()} gives (fitted as 0 or 1)
     * @return the pose
     */
    public static CameraPose of(float[] pose) {
        return new CameraPose(pose[0], pose[1], pose[2], pose[3], pose[4], pose[5], pose[6], pose[7], pose[8] != 0);
    }

    /** @return target xyz, quaternion xyzw, distance, fitted (1 or 0): 9 floats */
    public float[] toArray() {
        return new float[] {tx, ty, tz, qx, qy, qz, qw, distance, fitted ? 1 : 0};
    }
}
