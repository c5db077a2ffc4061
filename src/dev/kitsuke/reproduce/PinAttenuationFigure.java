package dev.kitsuke.reproduce;

import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.drag.DragMode;
import dev.kitsuke.drag.PinDistortion;
import dev.kitsuke.drag.PinMode;
import dev.kitsuke.drag.Pins;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Fig. 11: three pins across the front of the dressed T-shirt at waist height, and a drag of 8 cm
 * down from the chest above them, with naive pins (only held) and with the paper's attenuated pins;
 * the distortion is the edge strain within {@value #RADIUS} m of the pins.
 */
public final class PinAttenuationFigure implements Figure {
    /** Radius around the pins within which the distortion is measured, metres. */
    public static final double RADIUS = 0.04;
    /**
     * The coarsest garment the figure drags, metres: at the quick settings' 2.5 cm only about a hundred
     * edges lie near the pins, too few to tell one way of pinning from the other.
     */
    public static final double COARSEST_EDGE = 0.015;

    @Override
    public int[] numbers() {
        return new int[] {11};
    }

    @Override
    public String title() {
        return "Naive vs attenuated pins";
    }

    @Override
    public String claim() {
        return "Simply not moving pinned vertices gives unnatural distortion next to the pins (naive); attenuating the "
                + "drag by the distance to the pins gives the desirable effect.";
    }

    /** @return the T-shirt's request at {@link #COARSEST_EDGE} */
    private static WrapRequest fine(Lab lab) {
        DefaultScene scene = DefaultScene.create();
        return lab.request(scene.pattern(), scene.bodyStrokes(), COARSEST_EDGE);
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        WrapResult r = lab.settings().edgeLength() <= COARSEST_EDGE ? lab.tshirt() : lab.wrap("tshirt-pins", fine(lab));
        ClothState base = r.state().copy();
        for (float x : new float[] {-0.08f, 0, 0.08f}) Pins.pin(base, x, 1.0f, 0.3f);
        int g = DragSetup.front(r, 1.18f);
        float[] to = DragSetup.by(base, g, 0, -0.08f, 0);
        ClothState attenuated = DragSetup.drag(lab, r, base, g, to, DragMode.SURFACE, PinMode.ATTENUATED);
        ClothState naive = DragSetup.drag(lab, r, base, g, to, DragMode.SURFACE, PinMode.NAIVE);
        PinDistortion before = PinDistortion.measure(r.model(), base.pos, base.pinned, RADIUS);
        PinDistortion a = PinDistortion.measure(r.model(), attenuated.pos, base.pinned, RADIUS);
        PinDistortion n = PinDistortion.measure(r.model(), naive.pos, base.pinned, RADIUS);
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("pins", Pins.count(base.pinned));
        m.put("radius", RADIUS);
        m.put("edgesNearPins", a.edges());
        m.put("beforeStrainMax", before.strainMax());
        m.put("beforeStrainMean", before.strainMean());
        m.put("naiveStrainMax", n.strainMax());
        m.put("naiveStrainMean", n.strainMean());
        m.put("attenuatedStrainMax", a.strainMax());
        m.put("attenuatedStrainMean", a.strainMean());
        boolean asPaper = a.strainMean() < n.strainMean() && a.strainMax() < n.strainMax();
        String finding = String.format(Locale.ROOT,
                "Edge strain within %.0f cm of %d pins (%d edges) after an 8 cm drag: naive max %.1f %% mean %.2f %%, "
                        + "attenuated max %.1f %% mean %.2f %% (before the drag max %.1f %% mean %.2f %%). %s",
                100 * RADIUS, Pins.count(base.pinned), a.edges(), 100 * n.strainMax(), 100 * n.strainMean(),
                100 * a.strainMax(), 100 * a.strainMean(), 100 * before.strainMax(), 100 * before.strainMean(),
                asPaper ? "As the paper says, attenuated pins distort the cloth next to them less."
                        : "Not the paper's way: attenuation does not reduce the distortion here.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            List<BufferedImage> panels = new ArrayList<>();
            for (ClothState s : List.of(naive, attenuated)) {
                int[] heat = GarmentMeasures.heat(r.model().tri, EdgeStrain.perVertex(r.model(), s.pos), 0.2);
                Overlay marks = DragSetup.pins(Overlay.builder(), s).build();
                panels.add(lab.shot(r.model().tri, s.pos, heat, marks, ViewPreset.FRONT, Pictures.UPPER_BODY));
            }
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(panels,
                    List.of(String.format(Locale.ROOT, "naive: max strain %.0f %%", 100 * n.strainMax()),
                            String.format(Locale.ROOT, "attenuated: max strain %.0f %%", 100 * a.strainMax())))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }
}
