package dev.kitsuke.reproduce;

import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.Relaxer;
import dev.kitsuke.pattern.DefaultScene;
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
 * Fig. 13: cloth edges through the arms and the neck, counted against the arm and neck capsules, with
 * the body's bones in the relaxation and without: for the coarse fitted T-shirt wrapped both ways,
 * and for coarse sheets across the left forearm and the neck whose edges pass through them with every
 * vertex outside ({@link SlicingSheet}).
 */
public final class BonesFigure implements Figure {
    /** The sheets across the thin parts: vertices along and across the bone, collision iterations. */
    static final int SHEET_ALONG = 3, SHEET_ACROSS = 4, SHEET_ITERATIONS = 40;
    /** Spacing of the sheets, metres: wider than the forearm and the neck are thick. */
    static final float SHEET_SPACING = 0.13f;

    @Override
    public int[] numbers() {
        return new int[] {13};
    }

    @Override
    public String title() {
        return "Bones on and off";
    }

    @Override
    public String claim() {
        return "Vertex-level collision fails where the body is thin (neck, arms): cloth edges pass through. "
                + "Simple bones inside the body stop edges from passing through.";
    }

    /** Relaxation after the coarse wraps: short, as while dressing, when edges sink in and pass through. */
    public static final int COARSE_RELAX_ITERATIONS = 40;

    /**
     * @param lab the lab
     * @return the coarse fitted T-shirt with the body's bones (Fig. 13 and 14 share it): tight over the
     *         shoulders, where the body curves most under a garment
     */
    static WrapRequest coarse(Lab lab) {
        DefaultScene scene = DefaultScene.fittedTshirt();
        return lab.request(scene.pattern(), scene.bodyStrokes(), lab.settings().coarseEdgeLength())
                .withRelaxIterations(COARSE_RELAX_ITERATIONS);
    }

    /**
     * @param bones all bones
     * @return the arm and neck bones
     */
    static BoneSet armsAndNeck(BoneSet bones) {
        List<Bone> keep = new ArrayList<>();
        for (Bone b : bones.bones()) {
            if (b.name().startsWith("upperarm") || b.name().startsWith("forearm") || b.name().startsWith("neck")) keep.add(b);
        }
        return new BoneSet(keep);
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        WrapRequest on = coarse(lab);
        WrapRequest off = new WrapRequest(on.body(), BoneSet.none(), on.pattern(), on.bodyStrokes(), on.edgeLength(), on.growth(),
                on.clearance(), on.params(), on.relaxIterations(), on.refine());
        WrapResult with = lab.wrap("tshirt-coarse", on);
        WrapResult without = lab.wrap("tshirt-coarse-no-bones", off);
        BoneSet limbs = armsAndNeck(lab.bones());
        int throughWith = through(limbs, with), throughWithout = through(limbs, without);
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("edgeLength", on.edgeLength());
        m.put("bones", lab.bones().bones().size());
        m.put("withBonesEdgesThroughArmsAndNeck", throughWith);
        m.put("withoutBonesEdgesThroughArmsAndNeck", throughWithout);
        m.put("withBonesCrossingEdges", with.quality().crossingEdges());
        m.put("withoutBonesCrossingEdges", without.quality().crossingEdges());
        m.put("withBonesPenetratingVertices", with.quality().penetratingVertices());
        m.put("withoutBonesPenetratingVertices", without.quality().penetratingVertices());
        int[] sheetWith = new int[2], sheetWithout = new int[2];
        List<SlicingSheet.Sheet> sheets = new ArrayList<>();
        for (String name : List.of("forearm.L", "neck")) {
            Bone bone = bone(lab.bones(), name);
            int i = name.equals("neck") ? 1 : 0;
            for (int withBones = 1; withBones >= 0; withBones--) {
                SlicingSheet.Sheet sheet = SlicingSheet.across(bone, SHEET_ALONG, SHEET_ACROSS, SHEET_SPACING);
                BoneSet b = withBones == 1 ? lab.bones() : BoneSet.none();
                new Relaxer(sheet.cloth().model(), lab.body(), b, on.params().withGravityStep(0)).relax(sheet.state(), SHEET_ITERATIONS);
                int n = limbs.countEdgesThrough(sheet.state().pos, sheet.cloth().model().edges, sheet.cloth().model().edgeCount());
                if (withBones == 1) sheetWith[i] = n; else sheetWithout[i] = n;
                sheets.add(sheet);
            }
        }
        m.put("forearmSheetWithBonesEdgesThrough", sheetWith[0]);
        m.put("forearmSheetWithoutBonesEdgesThrough", sheetWithout[0]);
        m.put("neckSheetWithBonesEdgesThrough", sheetWith[1]);
        m.put("neckSheetWithoutBonesEdgesThrough", sheetWithout[1]);
        boolean sheetsAsPaper = sheetWith[0] + sheetWith[1] < sheetWithout[0] + sheetWithout[1];
        boolean asPaper = throughWith <= throughWithout && sheetsAsPaper;
        String finding = String.format(Locale.ROOT,
                "%.1f cm edges: with the %d fitted bones, %d cloth edges pass through the arm and neck capsules "
                        + "(%d edges cross the body surface); without bones, %d (%d cross the surface)%s. A sheet of %.0f cm edges "
                        + "across the forearm and one across the neck, after %d iterations of collision: %d and %d edges "
                        + "through with bones, %d and %d without. %s",
                100 * on.edgeLength(), lab.bones().bones().size(), throughWith, with.quality().crossingEdges(),
                throughWithout, without.quality().crossingEdges(),
                throughWith == throughWithout ? ": on the T-shirt the vertex collision alone keeps edges out of the arms and neck" : "",
                100 * SHEET_SPACING, SHEET_ITERATIONS, sheetWith[0], sheetWith[1], sheetWithout[0], sheetWithout[1],
                asPaper ? "As the paper says, bones stop edges passing through the thin parts where the vertex collision lets them."
                        : "Not the paper's way: bones do not reduce the edges through the thin parts.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            lab.pictures().setWireframe(true);
            List<BufferedImage> panels = new ArrayList<>();
            for (WrapResult r : List.of(with, without)) {
                panels.add(lab.pictures().view(lab.body().mesh(), r.model().tri, r.state().pos, null, lab.bones(), null,
                        ViewPreset.FRONT, Pictures.UPPER_BODY));
            }
            for (int k = 0; k < 2; k++) {
                SlicingSheet.Sheet sheet = sheets.get(k);
                panels.add(lab.pictures().view(lab.body().mesh(), sheet.cloth().model().tri, sheet.state().pos, null, lab.bones(), null,
                        ViewPreset.FRONT, around(bone(lab.bones(), "forearm.L"))));
            }
            lab.pictures().setWireframe(false);
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(panels,
                    List.of("T-shirt, bones on: " + throughWith + " through", "T-shirt, bones off: " + throughWithout + " through",
                            "forearm sheet, bones on: " + sheetWith[0], "bones off: " + sheetWithout[0]))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }

    /** A box 12 cm around a bone, for framing it. */
    private static float[] around(Bone b) {
        float m = 0.12f;
        return new float[] {Math.min(b.ax(), b.bx()) - m, Math.min(b.ay(), b.by()) - m, Math.min(b.az(), b.bz()) - m,
            Math.max(b.ax(), b.bx()) + m, Math.max(b.ay(), b.by()) + m, Math.max(b.az(), b.bz()) + m};
    }

    private static Bone bone(BoneSet bones, String name) {
        for (Bone b : bones.bones()) if (b.name().equals(name)) return b;
        throw new IllegalStateException("the fitted bones have no " + name);
    }

    private static int through(BoneSet limbs, WrapResult r) {
        return limbs.countEdgesThrough(r.state().pos, r.model().edges, r.model().edgeCount());
    }
}
