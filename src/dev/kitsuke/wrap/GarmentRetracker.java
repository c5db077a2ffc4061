package dev.kitsuke.wrap;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.cloth.Relaxer;

/**
 * Moves a garment from one body onto another of the same pose (a different character, or the same one
 * rescaled): each cloth vertex keeps the body point it lies over and its offset from it. The old
 * body's nearest point goes into the new body's frame ({@link BodyFrameMap}), the new body's nearest
 * point to that is found (BVH), and the vertex is put at its
 * old offset from it, lifted along the new outward normal where that leaves it lower than
 * {@link #MIN_CLEARANCE} (so the cloth starts outside); onto the same body a vertex outside it stays where
 * it was. A short relaxation on the new body and bones then settles the cloth. Pins are kept.
 */
public final class GarmentRetracker {
    /** Height above the new body given to vertices that were inside the old one, metres. */
    public static final float MIN_CLEARANCE = 0.002f;
    /** Relaxation iterations after the move, by default. */
    public static final int DEFAULT_RELAX_ITERATIONS = 30;

    private GarmentRetracker() {
    }

    /**
     * @param model      the cloth
     * @param from       its state on the old body (read only)
     * @param oldBody    the body it is on
     * @param newBody    the body to move it to
     * @param bones      the new body's bones
     * @param iterations relaxation iterations after the move (0: none)
     * @return a new state on the new body, tracked
     */
    public static ClothState retrack(ClothModel model, ClothState from, Body oldBody, Body newBody, BoneSet bones, int iterations) {
        BodyFrameMap frames = BodyFrameMap.between(oldBody, newBody);
        float[] q = new float[3];
        ClothState to = from.copy();
        float[] p = to.pos;
        SurfacePoint s = new SurfacePoint();
        for (int v = 0; v < model.vertexCount; v++) {
            int o = 3 * v;
            // the old surface point under the vertex, and the vertex's offset from it
            oldBody.nearest(p[o], p[o + 1], p[o + 2], s);
            float ox = p[o] - s.x, oy = p[o + 1] - s.y, oz = p[o + 2] - s.z;
            // that point in the new body's frame, then the new surface point nearest it
            frames.apply(s.x, s.y, s.z, q);
            newBody.nearest(q[0], q[1], q[2], s);
            // the same offset from there, lifted along the new normal where it would be lower than the clearance
            float h = ox * s.nx + oy * s.ny + oz * s.nz, d = Math.max(h, MIN_CLEARANCE) - h;
            p[o] = s.x + ox + d * s.nx;
            p[o + 1] = s.y + oy + d * s.ny;
            p[o + 2] = s.z + oz + d * s.nz;
        }
        to.setTracked(false);
        Relaxer relaxer = new Relaxer(model, newBody, bones, RelaxParams.defaults());
        relaxer.track(to);
        relaxer.relax(to, iterations);
        return to;
    }
}
