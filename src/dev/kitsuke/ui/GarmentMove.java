package dev.kitsuke.ui;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.wrap.GarmentRetracker;
import dev.kitsuke.wrap.WrapResult;

/**
 * The garment on the body shown, moved onto a body opened in its place (File &gt; Open body OBJ): re-tracked
 * and relaxed a little by {@link GarmentRetracker}, pins kept. The old garment is left as it was (undo
 * shows it again). Any thread.
 */
final class GarmentMove {
    private GarmentMove() {
    }

    /**
     * @param g       the garment
     * @param oldBody the body it is on
     * @param newBody the body to move it onto
     * @param bones   the new body's bones
     * @return a new garment on the new body, its figures measured
     */
    static Garment onto(Garment g, Body oldBody, Body newBody, BoneSet bones) {
        Garment.Snapshot now = g.snapshot();
        ClothState from = ClothState.of(g.model(), now.pos());
        System.arraycopy(now.pinned(), 0, from.pinned, 0, from.pinned.length);
        ClothState moved = GarmentRetracker.retrack(g.model(), from, oldBody, newBody, bones, GarmentRetracker.DEFAULT_RELAX_ITERATIONS);
        ClothQuality q = ClothQuality.measure(g.model(), moved.pos, newBody, bones);
        return new Garment(new WrapResult(g.mesh(), g.model(), moved, q, g.result().millis()), g.pattern(), newBody, bones, RelaxParams.defaults());
    }
}
