package dev.kitsuke.reproduce;

import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.pattern.DefaultScene;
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
 * Fig. 4 and 15: garments dressed by strokes on the default body: the T-shirt, the sleeveless top and
 * the skirt of {@link DefaultScene}, each with its wrap time and quality figures.
 */
public final class GalleryFigure implements Figure {
    /** The garments: name, scene, framing. */
    private record Garment(String name, DefaultScene scene, float[] frame) {
    }

    private static List<Garment> garments() {
        return List.of(new Garment("tshirt", DefaultScene.create(), Pictures.UPPER_BODY),
                new Garment("sleeveless", DefaultScene.sleevelessTop(), Pictures.UPPER_BODY),
                new Garment("skirt", DefaultScene.skirt(), Pictures.LOWER_BODY));
    }

    @Override
    public int[] numbers() {
        return new int[] {4, 15};
    }

    @Override
    public String title() {
        return "Garments dressed by strokes";
    }

    @Override
    public String claim() {
        return "Garments are dressed on the character by drawing lines, in a few seconds each (the algorithm is best "
                + "effort: inconsistent strokes may give broken results).";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("edgeLength", lab.settings().edgeLength());
        List<BufferedImage> panels = new ArrayList<>();
        List<String> captions = new ArrayList<>();
        StringBuilder text = new StringBuilder();
        boolean asPaper = true;
        for (Garment g : garments()) {
            WrapResult r = g.name().equals("tshirt") ? lab.tshirt()
                    : lab.wrap(g.name(), lab.request(g.scene().pattern(), g.scene().bodyStrokes(), lab.settings().edgeLength()));
            ClothQuality q = r.quality();
            m.put(g.name() + "Triangles", r.model().triangleCount());
            m.put(g.name() + "WrapMillis", r.millis());
            m.put(g.name() + "PenetratingVertices", q.penetratingVertices());
            m.put(g.name() + "CrossingEdges", q.crossingEdges());
            m.put(g.name() + "FlippedTriangles", q.flippedTriangles());
            m.put(g.name() + "NanVertices", q.nanVertices());
            m.put(g.name() + "StrainMax", q.edgeStrainMax());
            m.put(g.name() + "StrainMean", q.edgeStrainMean());
            m.put(g.name() + "MeetsQualityBars", q.meetsBars());
            long cpu = lab.cpuMillis(g.name());
            m.put(g.name() + "WrapCpuMillis", cpu);
            // the processor time: the wall-clock time grows with whatever else the machine runs
            asPaper &= q.nanVertices() == 0 && cpu <= LinesFigure.PAPER_MILLIS;
            text.append(String.format(Locale.ROOT, "%s: %d triangles in %.2f s (%.2f s of processor time), %d penetrating, %d crossing, "
                            + "%d flipped, strain max %.0f %% mean %.1f %%%s. ", g.name(), r.model().triangleCount(), r.millis() / 1000.0,
                    cpu / 1000.0, q.penetratingVertices(),
                    q.crossingEdges(), q.flippedTriangles(), 100 * q.edgeStrainMax(), 100 * q.edgeStrainMean(),
                    q.meetsBars() ? " (meets the quality bars)" : ""));
            if (lab.draws()) {
                panels.add(lab.shot(r.model().tri, r.state().pos, null, null, ViewPreset.FRONT, g.frame()));
                captions.add(String.format(Locale.ROOT, "%s, %.2f s", g.name(), r.millis() / 1000.0));
            }
        }
        text.append(asPaper ? "As the paper says, each is dressed within seconds." : "Not every garment was dressed within the paper's seconds.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) pictures.add(lab.pictures().write(id() + ".png", Pictures.row(panels, captions)));
        return new FigureReport(id(), title(), claim(), text.toString().trim(), asPaper, m, pictures);
    }
}
