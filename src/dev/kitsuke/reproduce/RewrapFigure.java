package dev.kitsuke.reproduce;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.pattern.DefaultPatterns;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Stroke2D;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.render.Palette;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.wrap.ClothPicker;
import dev.kitsuke.wrap.ClothStrokeConverter;
import dev.kitsuke.wrap.WrapResult;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Fig. 3: moving a dressed garment by strokes. On the dressed T-shirt, strokes are drawn on the cloth
 * down its centre front and centre back (picked by rays, as the 3D view picks them), and paired with
 * body strokes {@value #DROP} m lower; wrapping again moves the garment down the body.
 */
public final class RewrapFigure implements Figure {
    /** How far the new body strokes lie below the old ones, metres. */
    public static final float DROP = 0.06f;

    @Override
    public int[] numbers() {
        return new int[] {3};
    }

    @Override
    public String title() {
        return "Moving a dressed garment by strokes";
    }

    @Override
    public String claim() {
        return "The same stroke pairing works on a garment already on the body: strokes on the 3D cloth and on the body "
                + "move the cloth.";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        DefaultScene scene = DefaultScene.create();
        WrapResult r = lab.tshirt();
        List<Stroke2D> onCloth = new ArrayList<>();
        List<float[]> clothPoints = new ArrayList<>(), lowered = new ArrayList<>();
        for (int k = 0; k < 2; k++) {
            float[] line = scene.bodyStrokes().get(k);
            onCloth.add(pick(lab.body(), r, line, k + 1, clothPoints));
            lowered.add(lowered(lab.body(), line));
        }
        Pattern again = scene.pattern().withStrokes(onCloth);
        WrapResult moved = lab.wrap("tshirt-rewrapped", lab.request(again, lowered, lab.settings().edgeLength()));
        boolean[] front = GarmentMeasures.pieceVertices(r.mesh(), DefaultPatterns.FRONT);
        boolean[] back = GarmentMeasures.pieceVertices(r.mesh(), DefaultPatterns.BACK);
        double frontY = GarmentMeasures.meanShift(r.state().pos, moved.state().pos, front, 1);
        double backY = GarmentMeasures.meanShift(r.state().pos, moved.state().pos, back, 1);
        List<Double> follow = new ArrayList<>();
        double worst = 0;
        for (int k = 0; k < 2; k++) {
            double d = StrokeFidelity.meanDistance(moved.mesh(), moved.state().pos, onCloth.get(k), lowered.get(k));
            follow.add(d);
            worst = Double.isNaN(d) ? Double.POSITIVE_INFINITY : Math.max(worst, d);
        }
        ClothQuality q = moved.quality();
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("drop", DROP);
        m.put("frontMeanShiftY", frontY);
        m.put("backMeanShiftY", backY);
        m.put("strokeDistances", follow);
        m.put("strokeDistanceMax", worst);
        m.put("wrapMillis", moved.millis());
        m.put("penetratingVertices", q.penetratingVertices());
        m.put("crossingEdges", q.crossingEdges());
        m.put("strainMean", q.edgeStrainMean());
        boolean asPaper = worst <= LinesFigure.FOLLOWS && frontY < -DROP / 2 && backY < -DROP / 2;
        String finding = String.format(Locale.ROOT,
                "Strokes down the cloth's centre front and back, paired with body strokes %.0f cm lower: after Wrap again the "
                        + "front moved %+.1f cm and the back %+.1f cm in height; the cloth under the cloth strokes lies %s cm from "
                        + "the new body strokes; %d penetrating vertices, %d crossing edges, mean strain %.1f %%. %s",
                100 * DROP, 100 * frontY, 100 * backY, LinesFigure.centimetres(follow), q.penetratingVertices(), q.crossingEdges(),
                100 * q.edgeStrainMean(), asPaper ? "As the paper says, the strokes move the dressed garment."
                        : "Not the paper's way; see the numbers.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            List<BufferedImage> panels = List.of(
                    lab.shot(r.model().tri, r.state().pos, null, marks(lab.body(), clothPoints, lowered, r), ViewPreset.FRONT,
                            Pictures.UPPER_BODY),
                    lab.shot(moved.model().tri, moved.state().pos, null, marks(lab.body(), clothPoints, lowered, moved),
                            ViewPreset.FRONT, Pictures.UPPER_BODY));
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(panels,
                    List.of("strokes on the cloth (green) and body (magenta)", "after Wrap again"))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }

    /** The cloth strokes (green, where they were drawn) and the body strokes over a garment (magenta). */
    private static Overlay marks(Body body, List<float[]> clothPoints, List<float[]> bodyLines, WrapResult garment) {
        Overlay.Builder b = Overlay.builder();
        for (float[] c : clothPoints) b.polyline(c, 0x33CC55, 3);
        for (float[] s : bodyLines) b.polyline(StrokeMarks.overCloth(body, s, garment.model().tri, garment.state().pos), Palette.STROKE, 3);
        return b.build();
    }

    /** A stroke drawn on the cloth over a body polyline: a ray down the body normal at each point; the hits go to {@code hitsDest}. */
    private static Stroke2D pick(Body body, WrapResult r, float[] line, int order, List<float[]> hitsDest) {
        int n = line.length / 3;
        int[] tri = new int[n];
        float[] bary = new float[2 * n];
        SurfacePoint sp = new SurfacePoint();
        ClothPicker.Hit hit = new ClothPicker.Hit();
        float[] hits = new float[3 * n];
        int m = 0;
        for (int i = 0; i < n; i++) {
            body.nearest(line[3 * i], line[3 * i + 1], line[3 * i + 2], sp);
            float ox = sp.x + 0.3f * sp.nx, oy = sp.y + 0.3f * sp.ny, oz = sp.z + 0.3f * sp.nz;
            if (!ClothPicker.pick(r.state().pos, r.model().tri, ox, oy, oz, -sp.nx, -sp.ny, -sp.nz, hit)) continue;
            tri[m] = hit.tri;
            bary[2 * m] = hit.b1;
            bary[2 * m + 1] = hit.b2;
            hits[3 * m] = hit.x;
            hits[3 * m + 1] = hit.y;
            hits[3 * m + 2] = hit.z;
            m++;
        }
        hitsDest.add(Arrays.copyOf(hits, 3 * m));
        return ClothStrokeConverter.toPattern(r.triPiece(), r.cornerUv(), Arrays.copyOf(tri, m),
                Arrays.copyOf(bary, 2 * m), order);
    }

    /** A body polyline moved down by {@link #DROP} and put back on the surface. */
    private static float[] lowered(Body body, float[] line) {
        float[] out = new float[line.length];
        SurfacePoint sp = new SurfacePoint();
        for (int i = 0; i < line.length; i += 3) {
            body.nearest(line[i], line[i + 1] - DROP, line[i + 2], sp);
            out[i] = sp.x;
            out[i + 1] = sp.y;
            out[i + 2] = sp.z;
        }
        return out;
    }
}
