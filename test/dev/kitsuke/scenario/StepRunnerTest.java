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
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class StepRunnerTest {
    @Test
    void stepsPinDragAndRelaxTheDressedGarmentWithOneResultEach() {
        Body body = BodyLoader.loadDefault(new ArrayList<>());
        DefaultScene scene = DefaultScene.create();
        WrapRequest req = WrapRequest.of(body, BoneSet.none(), scene.pattern(), scene.bodyStrokes(), 0.02).withRelaxIterations(20);
        WrapResult r = Wrapper.wrap(req, WrapListener.NONE);
        float[] start = r.state().pos.clone();
        List<Step> steps = List.of(
                new Step.Pin(new float[] {0.12f, 0.95f, -0.3f, -0.12f, 0.95f, -0.3f}),
                new Step.Drag(new float[] {0, 1.1f, 0.3f}, new float[] {0, 1.04f, 0.3f}, DragMode.SURFACE, 10),
                new Step.Unpin(new float[] {0.12f, 0.95f, -0.3f}),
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
