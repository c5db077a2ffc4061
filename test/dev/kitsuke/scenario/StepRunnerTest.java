package dev.kitsuke.scenario;

import static org.assertj.core.api.Assertions.assertThat;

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
        List<StepResult> out = StepRunner.run(in, r);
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
        List<StepResult> out = StepRunner.run(steps, body, BoneSet.none(), r.model(), r.state(), req.params());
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
}
