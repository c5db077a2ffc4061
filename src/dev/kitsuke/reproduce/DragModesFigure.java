package dev.kitsuke.reproduce;

import dev.kitsuke.body.BodyContacts;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.drag.DragMode;
import dev.kitsuke.drag.PinMode;
import dev.kitsuke.pattern.DefaultPatterns;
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
 * Fig. 5: the same 10 cm downward drag at the centre front of the dressed T-shirt as a vertex drag, a
 * rigid drag and the paper's drag along the body surface; the displacement of every vertex is drawn as
 * colour (blue none, red 10 cm).
 */
public final class DragModesFigure implements Figure {
    /** The drag: down by this much, metres. */
    public static final float DROP = 0.10f;
    /** The modes compared, in the figure's order. */
    static final List<DragMode> MODES = List.of(DragMode.VERTEX, DragMode.RIGID, DragMode.SURFACE);

    @Override
    public int[] numbers() {
        return new int[] {5};
    }

    @Override
    public String title() {
        return "Vertex, rigid and surface drags";
    }

    @Override
    public String claim() {
        return "A vertex drag moves one vertex and its neighbours a little; a rigid drag translates the whole cloth, "
                + "through and off the body; the drag propagated along the body surface slides the whole garment over it.";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        WrapResult r = lab.tshirt();
        int g = DragSetup.front(r, 1.10f);
        float[] start = r.state().pos;
        float[] to = DragSetup.by(r.state(), g, 0, -DROP, 0);
        boolean[] back = GarmentMeasures.pieceVertices(r.mesh(), DefaultPatterns.BACK);
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("drag", DROP);
        List<BufferedImage> panels = new ArrayList<>();
        double[] backMoved = new double[MODES.size()], strain = new double[MODES.size()], moved = new double[MODES.size()];
        int[] pushedIn = new int[MODES.size()];
        for (int i = 0; i < MODES.size(); i++) {
            DragMode mode = MODES.get(i);
            ClothState s = DragSetup.drag(lab, r, r.state(), g, to, mode, PinMode.ATTENUATED);
            ClothQuality q = ClothQuality.measure(r.model(), s.pos, lab.body(), lab.bones());
            ClothState raw = DragSetup.propagated(lab, r, g, 0, -DROP, 0, mode);
            String key = mode.name().toLowerCase(Locale.ROOT);
            backMoved[i] = GarmentMeasures.meanDisplacement(start, s.pos, back);
            strain[i] = q.edgeStrainMax();
            moved[i] = GarmentMeasures.meanDisplacement(start, s.pos, null);
            pushedIn[i] = BodyContacts.countInside(lab.body(), raw.pos, r.model().vertexCount);
            m.put(key + "GrabbedMoved", GarmentMeasures.displacement(start, s.pos, g));
            m.put(key + "BackMeanDisplacement", backMoved[i]);
            m.put(key + "MeanDisplacement", moved[i]);
            m.put(key + "StrainMax", q.edgeStrainMax());
            m.put(key + "StrainMean", q.edgeStrainMean());
            m.put(key + "PenetratingVertices", q.penetratingVertices());
            m.put(key + "PropagatedInsideVertices", pushedIn[i]);
            if (lab.draws()) {
                int[] heat = GarmentMeasures.heat(r.model().tri, GarmentMeasures.displacements(start, s.pos), DROP);
                panels.add(lab.shot(r.model().tri, s.pos, heat, null, ViewPreset.FRONT, Pictures.UPPER_BODY));
            }
        }
        int vertex = 0, rigid = 1, surface = 2;
        boolean asPaper = backMoved[surface] > 5 * backMoved[vertex] && moved[surface] > 5 * moved[vertex]
                && pushedIn[rigid] > pushedIn[surface];
        String finding = String.format(Locale.ROOT,
                "10 cm down at the centre front. Garment mean displacement: vertex %.1f cm, rigid %.1f cm, surface %.1f cm; "
                        + "back piece: vertex %.1f cm, rigid %.1f cm, surface %.1f cm. Largest edge strain after: vertex %.0f %%, rigid %.0f %%, surface %.0f %%. Vertices the drag itself puts "
                        + "inside the body (before relaxation): vertex %d, rigid %d, surface %d. %s",
                100 * moved[vertex], 100 * moved[rigid], 100 * moved[surface],
                100 * backMoved[vertex], 100 * backMoved[rigid], 100 * backMoved[surface],
                100 * strain[vertex], 100 * strain[rigid], 100 * strain[surface], pushedIn[vertex], pushedIn[rigid], pushedIn[surface],
                asPaper ? "As the paper says: the vertex drag moves the cloth near the grab only, the rigid drag pushes cloth into "
                        + "the body, the surface drag carries the whole garment along the body."
                        : "Not every part goes the paper's way; see the numbers.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(panels,
                    List.of("vertex drag", "rigid drag", "surface drag (paper)"))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }
}
