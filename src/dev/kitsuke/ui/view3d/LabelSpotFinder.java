package dev.kitsuke.ui.view3d;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.RayHits;
import dev.kitsuke.render.Camera;
import dev.kitsuke.wrap.ClothPicker;
import org.joml.Vector3f;

/**
 * Finds where a stroke's number goes in the 3D view: at the stroke's first point, in drawing order,
 * that the view shows. A point shows when the ray through its pixel, or through a pixel beside it
 * across the drawn line, meets neither the body nor the cloth well before it. The pixels beside it
 * matter on a silhouette: a stroke along the top of an arm seen from the front, or down the chest seen
 * from the side, lies just behind the outline, and only the outer half of its drawn line shows. The
 * cloth has no acceleration structure, so a stroke gets at most {@value #CLOTH_PICKS} rays tested
 * against it (those the body lets through, first points first): a stroke still hidden then, such as a
 * body stroke under the garment, gets no number. Not thread-safe (scratch vectors are reused); one per layer.
 */
final class LabelSpotFinder {
    /** How far in front of a point a surface may be and not hide it (a grazing ray may clip the surface near the point), metres. */
    static final float HIDDEN_SLACK = 0.03f;
    /** Most rays tested against the cloth for one stroke. */
    static final int CLOTH_PICKS = 3;

    private final Body body;
    private final RayHits hits = new RayHits();
    private final ClothPicker.Hit clothHit = new ClothPicker.Hit();
    private final Vector3f a = new Vector3f();
    private final Vector3f b = new Vector3f();
    private final Vector3f origin = new Vector3f();
    private final Vector3f dir = new Vector3f();
    private int picksLeft;

    /** @param body the body the strokes lie on */
    LabelSpotFinder(Body body) {
        this.body = body;
    }

    /**
     * The screen place of a stroke's number.
     *
     * @param camera    the camera of the frame (after {@code update})
     * @param line      #P*3 the stroke's points as drawn, in drawing order
     * @param halfWidth half the drawn line's width, pixels
     * @param clothPos  #V*3 the cloth's positions, or null without a garment
     * @param clothTri  #F*3 its triangles, or null
     * @param dest      receives pixel x and y (down positive) of the first point shown
     * @return whether some point of the stroke shows (dest is unchanged when none does)
     */
    boolean find(Camera camera, float[] line, float halfWidth, float[] clothPos, int[] clothTri, float[] dest) {
        int n = line.length / 3;
        picksLeft = CLOTH_PICKS;
        for (int i = 0; i < n && picksLeft > 0; i++) {
            camera.project(line[3 * i], line[3 * i + 1], line[3 * i + 2], a);
            if (a.z < 0 || a.z > 1 || a.x < 0 || a.y < 0 || a.x > camera.width() || a.y > camera.height()) continue;
            // across the line: perpendicular to its direction on screen here
            int j = i + 1 < n ? i + 1 : i - 1;
            float px = 0, py = 0;
            if (j >= 0) {
                camera.project(line[3 * j], line[3 * j + 1], line[3 * j + 2], b);
                float dx = b.x - a.x, dy = b.y - a.y, len = (float) Math.hypot(dx, dy);
                if (len > 1e-3f) {
                    px = -dy / len * halfWidth;
                    py = dx / len * halfWidth;
                }
            }
            float x = line[3 * i], y = line[3 * i + 1], z = line[3 * i + 2];
            float sx = a.x, sy = a.y;
            if (shows(camera, sx, sy, x, y, z, clothPos, clothTri) || (px != 0 || py != 0)
                    && (shows(camera, sx + px, sy + py, x, y, z, clothPos, clothTri) || shows(camera, sx - px, sy - py, x, y, z, clothPos, clothTri))) {
                dest[0] = sx;
                dest[1] = sy;
                return true;
            }
        }
        return false;
    }

    /** Whether the ray through a pixel meets no surface well before the point (its distance along that ray). */
    private boolean shows(Camera camera, float sx, float sy, float x, float y, float z, float[] clothPos, int[] clothTri) {
        camera.ray(sx, sy, origin, dir);
        float t = (x - origin.x) * dir.x + (y - origin.y) * dir.y + (z - origin.z) * dir.z - HIDDEN_SLACK;
        if (body.raycast(origin.x, origin.y, origin.z, dir.x, dir.y, dir.z, hits) > 0 && hits.t(0) < t) return false;
        if (clothPos == null) return true;
        if (picksLeft <= 0) return false;
        picksLeft--;
        return !ClothPicker.pick(clothPos, clothTri, origin.x, origin.y, origin.z, dir.x, dir.y, dir.z, clothHit)
                || clothHit.t >= t;
    }
}
