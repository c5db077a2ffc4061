package dev.kitsuke.reproduce;

import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.wrap.GrowthMode;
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
 * Fig. 8 and 9: the default T-shirt grown from the cloth itself (flat, the paper's choice) and along
 * the body, compared by their folded-over edges (what Fig. 9 shows), and by their flipped triangles and
 * edges through the body, right after growth and after the relaxation.
 */
public final class GrowthFigure implements Figure {
    @Override
    public int[] numbers() {
        return new int[] {8, 9};
    }

    @Override
    public String title() {
        return "Growing the garment from the cloth vs along the body";
    }

    @Override
    public String claim() {
        return "Growing along the body surface makes separately grown parts fold over each other, and relaxation can "
                + "hardly undo folds; growing from the cloth itself avoids that (the paper's choice).";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        WrapRequest request = lab.tshirtRequest();
        WrapResult along = lab.tshirt();
        WrapResult flat = lab.wrap("tshirt-from-cloth", request.withGrowth(GrowthMode.FROM_CLOTH));
        WrapResult alongRaw = lab.wrap("tshirt-unrelaxed", request.withRelaxIterations(0));
        WrapResult flatRaw = lab.wrap("tshirt-from-cloth-unrelaxed", request.withGrowth(GrowthMode.FROM_CLOTH).withRelaxIterations(0));
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("edgeLength", request.edgeLength());
        m.put("relaxIterations", request.relaxIterations());
        put(m, "fromCloth", flat);
        put(m, "alongBody", along);
        put(m, "fromClothGrown", flatRaw);
        put(m, "alongBodyGrown", alongRaw);
        int flatFolds = folds(flat), alongFolds = folds(along);
        boolean asPaper = flatFolds < alongFolds;
        boolean flipsMore = flat.quality().flippedTriangles() > along.quality().flippedTriangles();
        String finding = String.format(Locale.ROOT,
                "After relaxation, growing from the cloth leaves %d folded-over edges and %d flipped triangles (%d crossing edges, "
                        + "mean strain %.1f %%); growing along the body %d folded, %d flipped (%d crossing, mean strain %.1f %%). "
                        + "Right after growth: from the cloth %d folded / %d flipped, along the body %d / %d. %s",
                folds(flat), flat.quality().flippedTriangles(), flat.quality().crossingEdges(), 100 * flat.quality().edgeStrainMean(),
                folds(along), along.quality().flippedTriangles(), along.quality().crossingEdges(), 100 * along.quality().edgeStrainMean(),
                folds(flatRaw), flatRaw.quality().flippedTriangles(), folds(alongRaw), alongRaw.quality().flippedTriangles(),
                (asPaper ? "As the paper says, growing from the cloth folds fewer edges over. "
                        : "Not the paper's way: growing from the cloth folds as many edges over or more. ")
                        + (flipsMore ? "But it leaves more triangles facing the body and more edges through it: the flat sheets stand "
                        + "off the sides and the arms and meet in the air, which is why the wrap grows along the body by default."
                        : ""));
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            List<BufferedImage> panels = new ArrayList<>();
            for (WrapResult r : List.of(flat, along)) {
                for (ViewPreset v : List.of(ViewPreset.FRONT, ViewPreset.BACK)) {
                    panels.add(lab.shot(r.model().tri, r.state().pos, null, null, v, Pictures.UPPER_BODY));
                }
            }
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(panels,
                    List.of("from the cloth, front", "from the cloth, back", "along the body, front", "along the body, back"))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }

    private static int folds(WrapResult r) {
        return GarmentMeasures.foldedEdges(r.model(), r.state().pos);
    }

    private static void put(Map<String, Object> m, String prefix, WrapResult r) {
        ClothQuality q = r.quality();
        m.put(prefix + "FoldedEdges", folds(r));
        m.put(prefix + "FlippedTriangles", q.flippedTriangles());
        m.put(prefix + "CrossingEdges", q.crossingEdges());
        m.put(prefix + "PenetratingVertices", q.penetratingVertices());
        m.put(prefix + "StrainMean", q.edgeStrainMean());
        m.put(prefix + "StrainMax", q.edgeStrainMax());
        m.put(prefix + "WrapMillis", r.millis());
    }
}
