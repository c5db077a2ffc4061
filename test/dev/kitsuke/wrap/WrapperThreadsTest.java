package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.pattern.DefaultScene;
import java.util.ArrayList;
import org.junit.jupiter.api.Test;

/** A wrap relaxing on solver threads makes the garment the serial wrap makes, bit for bit. */
class WrapperThreadsTest {
    @Test
    void theDefaultTshirtWrappedOnThreadsIsTheSerialOne() {
        Body body = BodyLoader.loadDefault(new ArrayList<>());
        DefaultScene scene = DefaultScene.create();
        // refined half way, so the relaxer made anew for the refined cloth takes the threads too
        WrapRequest request = WrapRequest.of(body, BoneSet.fit(body), scene.pattern(), scene.bodyStrokes(), 0.035)
                .withRelaxIterations(40).withRefine(true);
        WrapResult serial = Wrapper.wrap(request, WrapListener.NONE);
        WrapResult parallel;
        try (SolverThreads threads = new SolverThreads(2)) {
            parallel = Wrapper.wrap(request, WrapListener.NONE, threads);
        }
        assertThat(parallel.model().triangleCount()).isEqualTo(serial.model().triangleCount());
        assertThat(parallel.state().pos).containsExactly(serial.state().pos);
        assertThat(parallel.quality()).isEqualTo(serial.quality());
    }
}
