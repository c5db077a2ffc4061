package dev.kitsuke.scenario;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.drag.DragMode;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import dev.kitsuke.wrap.Wrapper;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.drag.Pins;
import dev.kitsuke.mesh.LengthUnit;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.OptionalInt;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.io.BadInputException;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class StepRunnerTest {
    private static Body body;
    private static WrapRequest req;
    private static WrapResult dressed;

    @BeforeAll
    static void wrap() {
        body = BodyLoader.loadDefault(new ArrayList<>());
        DefaultScene scene = DefaultScene.create();
        req = WrapRequest.of(body, BoneSet.none(), scene.pattern(), scene.bodyStrokes(), 0.02).withRelaxIterations(20);
        dressed = Wrapper.wrap(req, WrapListener.NONE);
    }

    /** The dressed garment's vertex nearest to a rough point: steps name points on the cloth. */
    private static float[] onCloth(float x, float y, float z) {
        int v = Pins.nearestVertex(dressed.state().pos, x, y, z);
        float[] p = dressed.state().pos;
        return new float[] {p[3 * v], p[3 * v + 1], p[3 * v + 2]};
    }

    private static String cm(float[] p) {
        return "[" + p[0] * 100 + ", " + p[1] * 100 + ", " + p[2] * 100 + "]";
    }

    @Test
    void aScenarioFilesStepsRunInTheBodyFilesUnits(@TempDir Path dir) throws Exception {
        Path file = dir.resolve("s.json");
        float[] pin = onCloth(0.12f, 0.95f, -0.3f), from = onCloth(0, 1.1f, 0.3f);
        Files.writeString(file, "{\"steps\": [{\"pin\": [" + cm(pin) + "]}, {\"drag\": {\"from\": " + cm(from)
                + ", \"to\": [0, 106, 30], \"moves\": 4}}]}");
        Scenario sc = new Scenario(file, dir.resolve("body.obj"), "cm", null, dir.resolve("p.svg"), true, 0.02, List.of(), 20,
                dev.kitsuke.wrap.GrowthMode.ALONG_BODY, false);
        List<Step> read = StepReader.read(ScenarioReader.tree(file), file.toString(), LengthUnit.CM.metres());
        ScenarioInputs in = new ScenarioInputs(sc, body, LengthUnit.CM, BoneSet.none(), "none", null, req, read, List.of());
        ClothState s = dressed.state().copy();
        WrapResult r = new WrapResult(dressed.mesh(), dressed.model(), s, dressed.quality(), 0);
        List<StepResult> out = StepRunner.run(in, r).steps();
        assertThat(out).extracting(StepResult::kind).containsExactly("pin", "drag");
        // the pin, given in centimetres, lands on the vertex at that point in metres
        assertThat(s.pinned[Pins.nearestVertex(dressed.state().pos, pin[0], pin[1], pin[2])]).isTrue();
        assertThat(out.get(1).maxDisplacement()).isBetween(0.02, 0.2);
        assertThat(out.get(1).pinnedMoved()).isZero();
    }

    @Test
    void stepsPinDragAndRelaxTheDressedGarmentWithOneResultEach() {
        WrapResult r = new WrapResult(dressed.mesh(), dressed.model(), dressed.state().copy(), dressed.quality(), 0);
        float[] start = r.state().pos.clone();
        float[] a = onCloth(0.12f, 0.95f, -0.3f), b = onCloth(-0.12f, 0.95f, -0.3f);
        List<Step> steps = List.of(
                new Step.Pin(new float[] {a[0], a[1], a[2], b[0], b[1], b[2]}),
                new Step.Drag(onCloth(0, 1.1f, 0.3f), new float[] {0, 1.04f, 0.3f}, DragMode.SURFACE, 10),
                new Step.Unpin(a),
                new Step.Relax(10));
        List<StepResult> out = StepRunner.run(steps, req, r, null).steps();
        assertThat(out).extracting(StepResult::kind).containsExactly("pin", "drag", "unpin", "relax");
        assertThat(out).extracting(StepResult::pinned).containsExactly(2, 2, 1, 1);
        // pinning moves nothing; the drag moves the garment but not its pins
        assertThat(out.get(0).maxDisplacement()).isZero();
        StepResult drag = out.get(1);
        assertThat(drag.maxDisplacement()).isGreaterThan(0.05);
        assertThat(drag.meanDisplacement()).isGreaterThan(0.01);
        assertThat(drag.pinnedMoved()).isZero();
        assertThat(drag.quality().nanVertices()).isZero();
        assertThat(drag.quality().penetratingVertices()).isZero();
        assertThat(out.get(3).pinnedMoved()).isZero();
        double moved = 0;
        for (int i = 0; i < start.length; i++) moved = Math.max(moved, Math.abs(start[i] - r.state().pos[i]));
        assertThat(moved).isGreaterThan(0.05);
    }

    /** The cloth over a body polyline: the dressed garment's vertex nearest to each of its points. */
    private static float[] clothOver(float[] line) {
        float[] out = new float[line.length];
        for (int i = 0; i < line.length; i += 3) System.arraycopy(onCloth(line[i], line[i + 1], line[i + 2]), 0, out, i, 3);
        return out;
    }

    /** A body polyline moved down by dy and put back on the surface. */
    private static float[] lowered(float[] line, float dy) {
        float[] out = new float[line.length];
        SurfacePoint sp = new SurfacePoint();
        for (int i = 0; i < line.length; i += 3) {
            body.nearest(line[i], line[i + 1] - dy, line[i + 2], sp);
            out[i] = sp.x;
            out[i + 1] = sp.y;
            out[i + 2] = sp.z;
        }
        return out;
    }

    private static double meanY(float[] pos) {
        double sum = 0;
        for (int i = 1; i < pos.length; i += 3) sum += pos[i];
        return sum / (pos.length / 3);
    }

    @Test
    void aWrapStepWithStrokesOnTheClothMovesTheGarmentToItsNewBodyStrokes() {
        WrapResult r = new WrapResult(dressed.mesh(), dressed.model(), dressed.state().copy(), dressed.quality(), 0);
        List<Step.ClothStroke> pairs = new ArrayList<>();
        // Fig. 3: strokes down the cloth's centre front and back, paired with body strokes 6 cm lower; the sleeves
        // keep theirs (reached only through seams, they would dress twisted)
        List<float[]> lines = DefaultScene.create().bodyStrokes();
        for (int k = 0; k < lines.size(); k++) pairs.add(new Step.ClothStroke(clothOver(lines.get(k)), k < 2 ? lowered(lines.get(k), 0.06f) : lines.get(k)));
        Dressed d = StepRunner.run(List.of(new Step.Wrap(pairs, OptionalInt.empty()), new Step.Relax(5)), req, r, null);
        assertThat(d.steps()).extracting(StepResult::kind).containsExactly("wrap", "relax");
        assertThat(d.garment()).isNotSameAs(r);
        assertThat(d.pattern().strokes()).hasSize(4);
        assertThat(d.pattern().pieces()).isEqualTo(req.pattern().pieces());
        double shift = meanY(d.garment().state().pos) - meanY(r.state().pos);
        assertThat(shift).isBetween(-0.09, -0.02);
        StepResult wrap = d.steps().get(0);
        assertThat(wrap.meanDisplacement()).isBetween(0.02, 0.12);
        assertThat(wrap.quality().nanVertices()).isZero();
        assertThat(wrap.quality().penetratingVertices()).isZero();
        assertThat(wrap.quality().edgeStrainMax()).isFinite().isLessThan(0.3);
        assertThat(wrap.quality().edgeStrainMean()).isFinite().isLessThan(0.06);
        // the relax step runs on the new garment
        assertThat(d.steps().get(1).quality().vertices()).isEqualTo(d.garment().model().vertexCount);
        // the wrap's own figures are kept for metrics.json's wrapQuality
        assertThat(d.wrapQuality()).isSameAs(dressed.quality());
        assertThat(d.warnings()).isEmpty();
    }

    @Test
    void aWrapStepThatLeavesTheSleevesToTheSeamsAndDressesTwistedSaysSo() {
        WrapResult r = new WrapResult(dressed.mesh(), dressed.model(), dressed.state().copy(), dressed.quality(), 0);
        List<Step.ClothStroke> pairs = new ArrayList<>();
        // only the centre front and back: the sleeves reached through seams, and the garment goes on twisted
        for (float[] line : DefaultScene.create().bodyStrokes().subList(0, 2)) pairs.add(new Step.ClothStroke(clothOver(line), lowered(line, 0.06f)));
        Dressed d = StepRunner.run(List.of(new Step.Wrap(pairs, OptionalInt.empty())), req, r, null);
        assertThat(d.steps().get(0).quality().edgeStrainMax()).isGreaterThan(0.25);
        assertThat(d.warnings()).hasSize(1);
        assertThat(d.warnings().get(0)).startsWith("steps[0].wrap: strain up to ")
                .contains(" % with 2 pieces reached only through seams, without a stroke: ").contains("'left sleeve'").contains("'right sleeve'");
    }

    @Test
    void aWrapStepsBadStrokeIsNamedByStepStrokeAndPoint() {
        float[] line = DefaultScene.create().bodyStrokes().get(0);
        float[] cloth = clothOver(line);
        float[] far = cloth.clone();
        far[5] += 0.3f; // 30 cm out in front of the chest
        float[] one = onCloth(line[0], line[1], line[2]);
        float[] twice = {one[0], one[1], one[2], one[0], one[1], one[2]};
        Object[][] cases = {
            {far, "steps[1].wrap.strokes[0].cloth[1]: is 2", "cm from the garment (at most 5 cm)"},
            {twice, "steps[1].wrap.strokes[0].cloth: it has fewer than two points on one piece", ""},
        };
        for (Object[] c : cases) {
            WrapResult r = new WrapResult(dressed.mesh(), dressed.model(), dressed.state().copy(), dressed.quality(), 0);
            Step wrap = new Step.Wrap(List.of(new Step.ClothStroke((float[]) c[0], line)), OptionalInt.of(5));
            assertThatThrownBy(() -> StepRunner.run(List.of(new Step.Relax(1), wrap), req, r, null)).as((String) c[1])
                    .isInstanceOf(BadInputException.class).hasMessageStartingWith((String) c[1]).hasMessageContaining((String) c[2]);
        }
    }
}
