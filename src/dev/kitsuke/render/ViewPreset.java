package dev.kitsuke.render;

/**
 * The standard directions to look at a character from (+Y up, +Z the character's front).
 */
public enum ViewPreset {
    /** From in front (+Z), looking at the face. */
    FRONT(0f),
    /** From behind (-Z). */
    BACK((float) Math.PI),
    /** From the character's left (+X), seeing it in profile. */
    SIDE((float) (-Math.PI / 2));

    /** Rotation of the world about +Y that brings this side to face the camera, radians. */
    final float yaw;

    ViewPreset(float yaw) {
        this.yaw = yaw;
    }
}
