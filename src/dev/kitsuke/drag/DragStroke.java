package dev.kitsuke.drag;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.cloth.ClothState;

/**
 * A whole drag gesture as a headless run or a test performs it: grab a vertex, move the cursor in equal
 * steps to a target taken to the body surface, release (the cloth settles). Each waypoint is the point of the straight line
 * from the grabbed vertex to the target, taken to the nearest body point and lifted along its normal to
 * the grabbed vertex's height above the body (so the cursor slides over the body as a mouse on the 3D
 * view would).
 */
public final class DragStroke {
    private DragStroke() {
    }

    /**
     * Performs a drag.
     *
     * @param dragger the dragger of the garment
     * @param s       the garment's state
     * @param body    the body the cursor slides over
     * @param vertex  the grabbed vertex
     * @param to      the target (metres), taken to the body surface
     * @param mode    the drag mode
     * @param pins    how pins act
     * @param moves   the number of mouse events the motion is split into, &gt;= 1
     * @return the tree of the grab
     */
    public static DependencyTree perform(Dragger dragger, ClothState s, Body body, int vertex, float[] to, DragMode mode,
                                         PinMode pins, int moves) {
        if (moves < 1) throw new IllegalArgumentException("moves must be >= 1, not " + moves);
        DependencyTree tree = dragger.grab(s, vertex, mode, pins);
        int i = 3 * vertex;
        float sx = s.pos[i], sy = s.pos[i + 1], sz = s.pos[i + 2];
        SurfacePoint sp = new SurfacePoint();
        body.nearest(sx, sy, sz, sp);
        float lift = sp.outside(sx, sy, sz) ? sp.distance : 0;
        for (int k = 1; k <= moves; k++) {
            float f = (float) k / moves;
            float x = sx + f * (to[0] - sx), y = sy + f * (to[1] - sy), z = sz + f * (to[2] - sz);
            body.nearest(x, y, z, sp);
            dragger.moveTo(s, sp.x + lift * sp.nx, sp.y + lift * sp.ny, sp.z + lift * sp.nz);
        }
        dragger.release(s);
        return tree;
    }
}
