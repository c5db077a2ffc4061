package dev.kitsuke.reproduce;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.render.Palette;
import dev.kitsuke.wrap.BodyStroke;
import dev.kitsuke.wrap.ClothPicker;
import java.util.List;

/**
 * Body strokes as the figures draw them, the way the 3D view does: resampled every centimetre and laid
 * on the body surface, so that a stroke along a curved part (the top of an arm) does not cut through it
 * or stand off it; over a garment, each sample goes out along the body normal to the cloth it meets, so
 * the stroke shows on the garment right over the body stroke.
 */
final class StrokeMarks {
    /** Spacing of the samples, metres (as the 3D view's). */
    static final double SPACING = 0.01;
    /** Farthest out along the normal that the cloth is looked for, metres (the garment stands 1.5 cm off). */
    static final float CLOTH_REACH = 0.06f;
    /** How far over the cloth a sample is put, metres, so that the cloth does not hide it. */
    static final float OVER_CLOTH = 0.003f;

    private StrokeMarks() {
    }

    /**
     * @param body a body
     * @param line #Q*3 points near it, in order
     * @return #P*3 the stroke resampled on the body surface
     */
    static float[] onBody(Body body, float[] line) {
        return BodyStroke.onSurface(body, line, SPACING, null).samples();
    }

    /**
     * @param body a body
     * @param line #Q*3 points near it, in order
     * @param tri  #F*3 the garment's triangles
     * @param pos  #V*3 its positions
     * @return #P*3 the stroke on the body surface, each sample moved out along the body normal to just over
     *         the cloth where the cloth is within {@link #CLOTH_REACH}
     */
    static float[] overCloth(Body body, float[] line, int[] tri, float[] pos) {
        float[] s = onBody(body, line);
        SurfacePoint sp = new SurfacePoint();
        ClothPicker.Hit hit = new ClothPicker.Hit();
        for (int i = 0; i < s.length; i += 3) {
            body.nearest(s[i], s[i + 1], s[i + 2], sp);
            if (!ClothPicker.pick(pos, tri, sp.x, sp.y, sp.z, sp.nx, sp.ny, sp.nz, hit) || hit.t > CLOTH_REACH) continue;
            float t = hit.t + OVER_CLOTH;
            s[i] = sp.x + t * sp.nx;
            s[i + 1] = sp.y + t * sp.ny;
            s[i + 2] = sp.z + t * sp.nz;
        }
        return s;
    }

    /** @return the body strokes on the body, as magenta polylines */
    static Overlay onBody(Body body, List<float[]> lines) {
        Overlay.Builder b = Overlay.builder();
        for (float[] l : lines) b.polyline(onBody(body, l), Palette.STROKE, 3);
        return b.build();
    }

    /** @return the body strokes over a garment ({@link #overCloth}), as magenta polylines */
    static Overlay overCloth(Body body, List<float[]> lines, int[] tri, float[] pos) {
        Overlay.Builder b = Overlay.builder();
        for (float[] l : lines) b.polyline(overCloth(body, l, tri, pos), Palette.STROKE, 3);
        return b.build();
    }
}
