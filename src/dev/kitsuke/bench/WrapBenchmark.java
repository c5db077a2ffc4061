package dev.kitsuke.bench;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import dev.kitsuke.wrap.Wrapper;
import java.util.ArrayList;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

/**
 * The whole Wrap of the default scene: the default T-shirt meshed at {@value #EDGE_LENGTH} m (about 8k
 * cloth triangles, the size the target is set for) on the default body with its bones, from the four
 * stroke pairs to the relaxed garment, with the request's defaults, on one thread or on as many as the
 * window uses ({@code threads}). Figures {@code wrapMs} (all) and {@code wrapOneThreadMs}.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 2)
@Measurement(iterations = 5, time = 2)
@Fork(1)
public class WrapBenchmark {
    /** Cloth edge length, metres: 1.3 cm gives the default T-shirt 7970 triangles (1 cm: 13.5k). */
    public static final double EDGE_LENGTH = 0.013;
    /** Solver threads: "1", or "all" as the window has them. */
    @Param({"1", "all"})
    public String threads;
    private SolverThreads team;
    private WrapRequest request;

    /** Loads the body, its bones and the default scene once. */
    @Setup
    public void setup() {
        Body body = BodyLoader.loadDefault(new ArrayList<>());
        DefaultScene scene = DefaultScene.create();
        request = WrapRequest.of(body, BoneSet.fit(body), scene.pattern(), scene.bodyStrokes(), EDGE_LENGTH);
        team = SolverThreads.of(threads);
    }

    /** Ends the solver threads. */
    @TearDown
    public void tearDown() {
        team.close();
    }

    /** @return the dressed garment */
    @Benchmark
    public WrapResult wrap() {
        return Wrapper.wrap(request, WrapListener.NONE, team);
    }
}
