package dev.kitsuke.ui;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.wrap.BodyFrameMap;
import dev.kitsuke.wrap.GarmentRetracker;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import dev.kitsuke.wrap.WrapResult;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The garment on the body shown, moved onto a body opened in its place (File &gt; Open body OBJ): re-tracked
 * and relaxed a little by {@link GarmentRetracker}, pins kept; and the strokes with it. The old garment
 * and strokes are left as they were (undo shows them again). Any thread.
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
        WrapResult was = g.result();
        return new Garment(new WrapResult(g.mesh(), g.model(), moved, q, was.millis(), was.triPiece(), was.cornerUv()), g.pattern(), newBody, bones,
                RelaxParams.defaults());
    }

    /**
     * The strokes onto a body opened in place of theirs, as the garment moves (the same pose assumed):
     * each body stroke point taken into the new body's frame as {@link GarmentRetracker} takes the cloth
     * ({@link BodyFrameMap}), then to the nearest point of the
     * new surface; numbers kept. Cloth strokes name triangles of the garment: they stay when it moves
     * along, else go with it.
     *
     * @param set          the strokes on the old body
     * @param oldBody      the body they are on
     * @param newBody      the body opened
     * @param garmentMoved whether the garment moves onto the new body
     * @return the strokes on the new body
     */
    static StrokeSet strokesOnto(StrokeSet set, Body oldBody, Body newBody, boolean garmentMoved) {
        BodyFrameMap frames = BodyFrameMap.between(oldBody, newBody);
        float[] q = new float[3];
        SurfacePoint s = new SurfacePoint();
        List<SurfaceStroke> out = new ArrayList<>();
        for (SurfaceStroke k : set.strokes()) {
            if (k.surface() == Surface.CLOTH) {
                if (garmentMoved) out.add(k);
                continue;
            }
            float[] p = k.points();
            for (int i = 0; i < p.length; i += 3) {
                frames.apply(p[i], p[i + 1], p[i + 2], q);
                newBody.nearest(q[0], q[1], q[2], s);
                p[i] = s.x;
                p[i + 1] = s.y;
                p[i + 2] = s.z;
            }
            out.add(SurfaceStroke.onBody(p, k.order()));
        }
        return StrokeSet.of(out);
    }

    /**
     * @param file        the body opened
     * @param garment     whether a garment moved onto it
     * @param bodyStrokes how many body strokes moved onto it
     * @param warnings    the lines about it from loading
     * @return what the status bar says: what came along, and the first warning
     */
    static String opened(Path file, boolean garment, int bodyStrokes, List<String> warnings) {
        String strokes = bodyStrokes == 0 ? "" : bodyStrokes == 1 ? "the body stroke" : "the " + bodyStrokes + " body strokes";
        String along = garment && !strokes.isEmpty() ? "the garment and " + strokes : garment ? "the garment" : strokes;
        return "Opened " + file + (along.isEmpty() ? "" : "; " + along + " moved onto it")
                + (warnings.isEmpty() ? "" : " (" + warnings.get(0) + (warnings.size() > 1 ? ", +" + (warnings.size() - 1) + " more" : "") + ")");
    }
}
