package dev.kitsuke.reproduce;

import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Stroke2D;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.wrap.WrapResult;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Fig. 2: dressing by lines: the default body with its numbered strokes, and the default T-shirt
 * wrapped along them. How closely the garment follows the strokes: the mean distance from each pattern
 * stroke's points on the dressed cloth to its body stroke.
 */
public final class LinesFigure implements Figure {
    /** Farthest the cloth under a stroke may lie from its body stroke to count as following it, metres. */
    public static final double FOLLOWS = 0.04;
    /** The paper's wrap time, at most: "about 2–3 s" (milliseconds of processor time). */
    public static final long PAPER_MILLIS = 3000;

    @Override
    public int[] numbers() {
        return new int[] {2};
    }

    @Override
    public String title() {
        return "Dressing by drawing corresponding lines";
    }

    @Override
    public String claim() {
        return "Strokes drawn on the pattern and on the body, paired by number, place the garment: pattern stroke k goes "
                + "along body stroke k. The wrap takes about 2–3 s.";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        DefaultScene scene = DefaultScene.create();
        WrapResult r = lab.tshirt();
        Pattern p = scene.pattern();
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("edgeLength", lab.settings().edgeLength());
        m.put("triangles", r.model().triangleCount());
        m.put("wrapMillis", r.millis());
        long cpu = lab.cpuMillis("tshirt");
        m.put("wrapCpuMillis", cpu);
        double worst = 0;
        List<Double> each = new ArrayList<>();
        for (int k = 0; k < p.strokes().size(); k++) {
            Stroke2D s = p.strokes().get(k);
            double d = StrokeFidelity.meanDistance(r.mesh(), r.state().pos, s, scene.bodyStrokes().get(k));
            each.add(d);
            worst = Double.isNaN(d) ? Double.POSITIVE_INFINITY : Math.max(worst, d);
        }
        m.put("strokeDistances", each);
        m.put("strokeDistanceMax", worst);
        ClothQuality q = r.quality();
        m.put("penetratingVertices", q.penetratingVertices());
        m.put("crossingEdges", q.crossingEdges());
        m.put("flippedTriangles", q.flippedTriangles());
        m.put("strainMax", q.edgeStrainMax());
        m.put("strainMean", q.edgeStrainMean());
        boolean follows = worst <= FOLLOWS;
        // the processor time: the wall-clock time grows with whatever else the machine runs
        boolean asPaper = follows && cpu <= PAPER_MILLIS;
        String finding = String.format(Locale.ROOT,
                "%d stroke pairs, %d triangles, wrapped in %.2f s (%.2f s of processor time). The cloth under each pattern stroke lies %s cm from its body "
                        + "stroke (the garment stands 1.5 cm off the body). %d penetrating vertices, %d crossing edges, %d flipped "
                        + "triangles, strain max %.1f %% mean %.1f %%. %s",
                p.strokes().size(), r.model().triangleCount(), r.millis() / 1000.0, cpu / 1000.0, centimetres(each), q.penetratingVertices(),
                q.crossingEdges(), q.flippedTriangles(), 100 * q.edgeStrainMax(), 100 * q.edgeStrainMean(),
                asPaper ? "As the paper says." : follows ? "The garment follows the strokes, but the wrap took longer than the paper's 2–3 s."
                        : "The garment does not follow every stroke.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            Overlay over = StrokeMarks.overCloth(lab.body(), scene.bodyStrokes(), r.model().tri, r.state().pos);
            BufferedImage before = lab.shot(null, null, null, StrokeMarks.onBody(lab.body(), scene.bodyStrokes()), ViewPreset.FRONT,
                    Pictures.UPPER_BODY);
            BufferedImage after = lab.shot(r.model().tri, r.state().pos, null, over, ViewPreset.FRONT, Pictures.UPPER_BODY);
            BufferedImage back = lab.shot(r.model().tri, r.state().pos, null, over, ViewPreset.BACK, Pictures.UPPER_BODY);
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(List.of(before, after, back),
                    List.of("strokes on the body", "after Wrap, front", "after Wrap, back"))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }

    static String centimetres(List<Double> d) {
        StringBuilder s = new StringBuilder();
        for (double x : d) s.append(s.length() == 0 ? "" : ", ").append(String.format(Locale.ROOT, "%.1f", 100 * x));
        return s.toString();
    }
}
