package dev.kitsuke.reproduce;

import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.drag.DragMode;
import dev.kitsuke.drag.PinMode;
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
 * Fig. 10: a 10 cm sideways drag at the centre front of the dressed T-shirt (turning it about the
 * body), its vector propagated along the body surface (turned by the body normals) and along the
 * cloth (turned by the cloth's own normals). The stability figure is how much of the propagated
 * motion leaves the body's tangent plane: |d·n| / |d| summed over the garment, n the body normal at
 * each vertex's tracked point, for the propagation alone (before relaxation).
 */
public final class PropagationFigure implements Figure {
    /** The sideways drag, metres. */
    public static final float SHIFT = 0.10f;

    @Override
    public int[] numbers() {
        return new int[] {10};
    }

    @Override
    public String title() {
        return "Propagation along the body vs along the cloth";
    }

    @Override
    public String claim() {
        return "Turning the drag vector to follow the body surface is stable; turning it by the cloth's own surface is "
                + "unstable because wrinkles disturb it.";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        WrapResult r = lab.tshirt();
        int g = DragSetup.front(r, 1.10f);
        float[] to = DragSetup.by(r.state(), g, SHIFT, 0, 0);
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("drag", SHIFT);
        List<BufferedImage> panels = new ArrayList<>();
        double[] off = new double[2], strain = new double[2];
        int[] folds = new int[2];
        List<DragMode> modes = List.of(DragMode.SURFACE, DragMode.CLOTH_SURFACE);
        for (int i = 0; i < 2; i++) {
            DragMode mode = modes.get(i);
            ClothState raw = DragSetup.propagated(lab, r, g, SHIFT, 0, 0, mode);
            off[i] = offSurface(r.state().pos, raw);
            ClothState s = DragSetup.drag(lab, r, r.state(), g, to, mode, PinMode.ATTENUATED);
            ClothQuality q = ClothQuality.measure(r.model(), s.pos, lab.body(), lab.bones());
            strain[i] = q.edgeStrainMax();
            folds[i] = GarmentMeasures.foldedEdges(r.model(), s.pos);
            String key = i == 0 ? "alongBody" : "alongCloth";
            m.put(key + "OffSurfaceFraction", off[i]);
            m.put(key + "StrainMax", q.edgeStrainMax());
            m.put(key + "StrainMean", q.edgeStrainMean());
            m.put(key + "FoldedEdges", folds[i]);
            m.put(key + "PenetratingVertices", q.penetratingVertices());
            m.put(key + "GrabbedMoved", GarmentMeasures.displacement(r.state().pos, s.pos, g));
            if (lab.draws()) {
                int[] heat = GarmentMeasures.heat(r.model().tri, GarmentMeasures.displacements(r.state().pos, s.pos), SHIFT);
                panels.add(lab.shot(r.model().tri, s.pos, heat, null, ViewPreset.FRONT, Pictures.UPPER_BODY));
            }
        }
        boolean asPaper = off[1] > off[0];
        String finding = String.format(Locale.ROOT,
                "10 cm sideways at the centre front. Share of the propagated motion off the body's tangent plane: along the body "
                        + "%.1f %%, along the cloth %.1f %%. After the drag and relaxation: largest strain %.0f %% and %.0f %%, "
                        + "folded-over edges %d and %d. %s",
                100 * off[0], 100 * off[1], 100 * strain[0], 100 * strain[1], folds[0], folds[1],
                asPaper ? "As the paper says, the cloth's wrinkles turn its vectors off the body; the body's normals keep them on it."
                        : "Not the paper's way: the cloth's normals keep the motion on the body as well as the body's.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(panels, List.of("along the body (paper)", "along the cloth"))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }

    /** Sum over vertices of |d·n| over the sum of |d|, d the motion from {@code start}, n the tracked body normal. */
    static double offSurface(float[] start, ClothState s) {
        double normal = 0, total = 0;
        for (int v = 0; v < s.vertexCount(); v++) {
            double dx = s.pos[3 * v] - start[3 * v], dy = s.pos[3 * v + 1] - start[3 * v + 1], dz = s.pos[3 * v + 2] - start[3 * v + 2];
            normal += Math.abs(dx * s.normal[3 * v] + dy * s.normal[3 * v + 1] + dz * s.normal[3 * v + 2]);
            total += Math.sqrt(dx * dx + dy * dy + dz * dz);
        }
        return total > 0 ? normal / total : 0;
    }
}
