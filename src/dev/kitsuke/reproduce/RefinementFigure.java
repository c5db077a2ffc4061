package dev.kitsuke.reproduce;

import dev.kitsuke.body.BodyContacts;
import dev.kitsuke.body.SurfaceTracker;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.Relaxer;
import dev.kitsuke.cloth.Sqrt3Refiner;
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
 * Fig. 14: edges sunk into the body (crossing its surface) on the coarse fitted T-shirt ({@link dev.kitsuke.pattern.DefaultScene#fittedTshirt()}), wrapped
 * with the wrap's adaptive √3 refinement and without ({@link WrapRequest#refine()}); and the
 * unrefined garment relaxed further as it is against the same garment refined where the paper's edge
 * test flags it, then relaxed as long.
 */
public final class RefinementFigure implements Figure {
    /** Refinement rounds (each flags again on the refined cloth). */
    public static final int ROUNDS = 2;

    @Override
    public int[] numbers() {
        return new int[] {14};
    }

    @Override
    public String title() {
        return "Adaptive √3 subdivision on and off";
    }

    @Override
    public String claim() {
        return "Long edges sink into strongly curved body parts; the approximate edge-versus-body test flags them and "
                + "√3-subdivision refines the cloth there, which stops the edges sinking in.";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        WrapRequest request = BonesFigure.coarse(lab);
        WrapResult dressed = lab.wrap("tshirt-coarse", request);
        ClothModel model = dressed.model();
        int relax = BonesFigure.COARSE_RELAX_ITERATIONS / 2;
        ClothState plain = dressed.state().copy();
        Relaxer relaxer = new Relaxer(model, lab.body(), lab.bones(), request.params());
        relaxer.track(plain);
        boolean[] flags = new boolean[model.triangleCount()];
        int flagged = Sqrt3Refiner.flag(model, plain, flags);
        Sqrt3Refiner.Refined refined = Sqrt3Refiner.refine(model, plain.copy(), new SurfaceTracker(lab.body()),
                request.params().clothOffset(), Sqrt3Refiner.Limits.defaults(), ROUNDS);
        relaxer.relax(plain, relax);
        ClothState fine = refined.state();
        new Relaxer(refined.model(), lab.body(), lab.bones(), request.params()).relax(fine, relax);
        WrapResult wrapRefined = lab.wrap("tshirt-coarse-refined", request.withRefine(true));
        int wrapOff = dressed.quality().crossingEdges(), wrapOn = wrapRefined.quality().crossingEdges();
        int crossingOff = crossing(lab, model, plain), crossingOn = crossing(lab, refined.model(), fine);
        int insideOff = BodyContacts.countInside(lab.body(), plain.pos, model.vertexCount);
        int insideOn = BodyContacts.countInside(lab.body(), fine.pos, refined.model().vertexCount);
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("edgeLength", request.edgeLength());
        m.put("relaxIterations", relax);
        m.put("wrapOffTriangles", model.triangleCount());
        m.put("wrapOnTriangles", wrapRefined.model().triangleCount());
        m.put("wrapOffCrossingEdges", wrapOff);
        m.put("wrapOnCrossingEdges", wrapOn);
        m.put("wrapOnPenetratingVertices", wrapRefined.quality().penetratingVertices());
        m.put("flaggedTriangles", flagged);
        m.put("splitTriangles", refined.split());
        m.put("offTriangles", model.triangleCount());
        m.put("onTriangles", refined.model().triangleCount());
        m.put("offCrossingEdges", crossingOff);
        m.put("onCrossingEdges", crossingOn);
        m.put("offPenetratingVertices", insideOff);
        m.put("onPenetratingVertices", insideOn);
        boolean asPaper = wrapOn < wrapOff || crossingOn < crossingOff;
        String finding = String.format(Locale.ROOT,
                "%.1f cm edges: wrapped without refinement %d edges cross the body (%d triangles), with the wrap's refinement %d "
                        + "(%d triangles). On the unrefined garment the edge test flags %d of %d triangles; %d rounds split %d (%d triangles after). After %d more "
                        + "iterations, %d edges cross the body without refinement and %d with it (penetrating vertices %d and %d). %s",
                100 * request.edgeLength(), wrapOff, model.triangleCount(), wrapOn, wrapRefined.model().triangleCount(),
                flagged, model.triangleCount(), ROUNDS, refined.split(), refined.model().triangleCount(),
                relax, crossingOff, crossingOn, insideOff, insideOn,
                asPaper ? "As the paper says, refinement stops edges sinking in."
                        : "Not the paper's way: refinement does not reduce the sunk edges here.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            lab.pictures().setWireframe(true);
            List<BufferedImage> panels = List.of(
                    lab.shot(model.tri, dressed.state().pos, null, null, ViewPreset.FRONT, Pictures.UPPER_BODY),
                    lab.shot(wrapRefined.model().tri, wrapRefined.state().pos, null, null, ViewPreset.FRONT, Pictures.UPPER_BODY));
            lab.pictures().setWireframe(false);
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(panels,
                    List.of("√3 off: " + wrapOff + " sunk edges", "√3 on: " + wrapOn + " sunk edges"))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }

    private static int crossing(Lab lab, ClothModel m, ClothState s) {
        return BodyContacts.countCrossingEdges(lab.body(), s.pos, m.edges, m.edgeCount());
    }
}
