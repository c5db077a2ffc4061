package dev.kitsuke.ui.view3d;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.RayHits;
import dev.kitsuke.wrap.ClothPicker;

/**
 * The cloth vertex under the cursor, for the drag and pin tools: the corner nearest to where the pick
 * ray first meets the cloth ({@link ClothPicker}), unless the body is in front of it there.
 */
public final class ClothVertexPick {
    private ClothVertexPick() {
    }

    /**
     * @param cloth the garment now
     * @param body  the body (it hides the cloth behind it)
     * @param ox    ray origin
     * @param oy    ray origin
     * @param oz    ray origin
     * @param dx    ray direction, unit
     * @param dy    ray direction
     * @param dz    ray direction
     * @return the vertex, or -1 when the ray meets no cloth before the body
     */
    public static int vertex(StrokeTool3D.Cloth cloth, Body body, float ox, float oy, float oz, float dx, float dy, float dz) {
        ClothPicker.Hit h = new ClothPicker.Hit();
        if (!ClothPicker.pick(cloth.pos(), cloth.tri(), ox, oy, oz, dx, dy, dz, h)) return -1;
        RayHits b = new RayHits();
        if (body.raycast(ox, oy, oz, dx, dy, dz, b) > 0 && b.t(0) < h.t) return -1;
        // the corner with the largest barycentric weight is the nearest one to the hit in its triangle
        float b0 = 1 - h.b1 - h.b2;
        int corner = b0 >= h.b1 && b0 >= h.b2 ? 0 : h.b1 >= h.b2 ? 1 : 2;
        return cloth.tri()[3 * h.tri + corner];
    }
}
