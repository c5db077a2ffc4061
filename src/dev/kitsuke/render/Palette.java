package dev.kitsuke.render;

/**
 * The colours the 3D view and the 2D pattern editor share, as {@code 0xRRGGBB} ints, so that a
 * piece's front side is the same colour on the pattern and on the body.
 */
public final class Palette {
    /** The outer (front) side of cloth and of pattern pieces. */
    public static final int CLOTH_FRONT = 0x4F86C6;
    /** The inner (back) side of cloth, and of flipped pattern pieces. */
    public static final int CLOTH_BACK = 0xE3A857;
    /** The character's skin. */
    public static final int BODY = 0xCDBBA7;
    /** The 3D view's background. */
    public static final int BACKGROUND_3D = 0x3B3F46;
    /** Correspondence strokes, on the pattern and on the body. */
    public static final int STROKE = 0xE040FB;
    /** Bones (capsules inside the body), seen through it. */
    public static final int BONE = 0xE8D36A;
    /** Wireframe lines drawn over cloth. */
    public static final int WIREFRAME = 0x1E2228;

    private Palette() {
    }

    /**
     * Splits a colour into components.
     *
     * @param rgb  {@code 0xRRGGBB}
     * @param dest 3 floats in [0, 1]: red, green, blue
     * @return dest
     */
    public static float[] components(int rgb, float[] dest) {
        dest[0] = ((rgb >> 16) & 0xFF) / 255f;
        dest[1] = ((rgb >> 8) & 0xFF) / 255f;
        dest[2] = (rgb & 0xFF) / 255f;
        return dest;
    }
}
