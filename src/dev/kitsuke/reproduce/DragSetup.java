package dev.kitsuke.reproduce;

import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.Relaxer;
import dev.kitsuke.drag.DependencyTree;
import dev.kitsuke.drag.DragMode;
import dev.kitsuke.drag.DragStroke;
import dev.kitsuke.drag.Dragger;
import dev.kitsuke.drag.PinMode;
import dev.kitsuke.drag.Pins;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.wrap.WrapResult;

/** Drags on the lab's dressed default T-shirt, as the drag figures (5, 6, 7, 10, 11) perform them. */
final class DragSetup {
    /** Pins drawn as white points. */
    static final int PIN_RGB = 0xFFFFFF;

    private DragSetup() {
    }

    /** The T-shirt vertex nearest to the centre front at height y (seen from in front). */
    static int front(WrapResult r, float y) {
        return Pins.nearestVertex(r.state().pos, 0, y, 0.3f);
    }

    /**
     * Drags a copy of a state.
     *
     * @param lab    the lab (body, bones, settings' moves)
     * @param r      the garment
     * @param start  the state to start from (not changed)
     * @param vertex the grabbed vertex
     * @param to     the target, metres
     * @param mode   the drag mode
     * @param pins   how pins act
     * @return the state after the drag
     */
    static ClothState drag(Lab lab, WrapResult r, ClothState start, int vertex, float[] to, DragMode mode, PinMode pins) {
        ClothState s = start.copy();
        DragStroke.perform(dragger(lab, r), s, lab.body(), vertex, to, mode, pins, lab.settings().dragMoves());
        return s;
    }

    /** A dragger of the garment relaxing the default iterations between events. */
    static Dragger dragger(Lab lab, WrapResult r) {
        return new Dragger(r.model(), new Relaxer(r.model(), lab.body(), lab.bones(), lab.tshirtRequest().params()));
    }

    /** The propagation of one whole drag vector alone, on a copy, without relaxation. */
    static ClothState propagated(Lab lab, WrapResult r, int vertex, float dx, float dy, float dz, DragMode mode) {
        ClothState s = r.state().copy();
        Dragger d = new Dragger(r.model(), new Relaxer(r.model(), lab.body(), lab.bones(), lab.tshirtRequest().params()), 0);
        DependencyTree tree = d.grab(s, vertex, mode, PinMode.ATTENUATED);
        if (tree.count > 0) d.propagate(s, dx, dy, dz);
        d.release();
        return s;
    }

    /** Target: the vertex's position moved by (dx, dy, dz). */
    static float[] by(ClothState s, int v, float dx, float dy, float dz) {
        return new float[] {s.pos[3 * v] + dx, s.pos[3 * v + 1] + dy, s.pos[3 * v + 2] + dz};
    }

    /** The pins of a state as points, added to a builder. */
    static Overlay.Builder pins(Overlay.Builder b, ClothState s) {
        int n = Pins.count(s.pinned);
        if (n == 0) return b;
        float[] p = new float[3 * n];
        int k = 0;
        for (int v = 0; v < s.vertexCount(); v++) {
            if (!s.pinned[v]) continue;
            System.arraycopy(s.pos, 3 * v, p, 3 * k++, 3);
        }
        return b.points(p, PIN_RGB, 6);
    }
}
