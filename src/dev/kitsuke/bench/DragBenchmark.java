package dev.kitsuke.bench;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.Relaxer;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.drag.DependencyTree;
import dev.kitsuke.drag.DragMode;
import dev.kitsuke.drag.Dragger;
import dev.kitsuke.drag.PinMode;
import dev.kitsuke.drag.Pins;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import dev.kitsuke.wrap.Wrapper;
import java.util.ArrayList;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;

/**
 * Surface drags of the default T-shirt wrapped on the default body at {@value #EDGE_LENGTH} m edges
 * (about 10k vertices), with fitted bones and two pins on the back hem, on one thread or on as many as
 * the window uses ({@code threads}: 1 or all, {@link SolverThreads#ofProcessors()}):
 * {@link #event} is one mouse event (propagation plus {@link Dragger#DEFAULT_RELAX_ITERATIONS}
 * relaxation iterations), 5 mm down then 5 mm up in turn so the garment stays where it was dressed;
 * {@link #propagation} and {@link #relaxation} are its two parts alone; {@link #grab} is the mouse-down (the dependency tree with its attenuation).
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class DragBenchmark {
    /** Cloth edge length of the benchmark's garment, metres (about 10k vertices). */
    public static final double EDGE_LENGTH = 0.008;
    /** Drag vector of one event, metres. */
    public static final float STEP = 0.005f;

    /** Solver threads: "1", or "all" as the window has them. */
    @Param({"1", "all"})
    public String threads;
    private SolverThreads team;
    private WrapResult dressed;
    private Dragger dragger;
    private Relaxer relaxer;
    private ClothState state;
    private int grabbed;
    private float sign = -1;

    /** Wraps the garment and pins two points of the back hem. */
    @Setup(Level.Trial)
    public void setUp() {
        Body body = BodyLoader.loadDefault(new ArrayList<>());
        BoneSet bones = BoneSet.fit(body);
        DefaultScene scene = DefaultScene.create();
        WrapRequest request = WrapRequest.of(body, bones, scene.pattern(), scene.bodyStrokes(), EDGE_LENGTH).withRelaxIterations(30);
        team = SolverThreads.of(threads);
        dressed = Wrapper.wrap(request, WrapListener.NONE, team);
        Pins.pin(dressed.state(), 0.1f, 0.95f, -0.2f);
        Pins.pin(dressed.state(), -0.1f, 0.95f, -0.2f);
        relaxer = new Relaxer(dressed.model(), body, bones, request.params(), team);
        dragger = new Dragger(dressed.model(), relaxer);
        grabbed = Pins.nearestVertex(dressed.state().pos, 0, 1.10f, 0.3f);
        state = dressed.state().copy();
        System.out.println("drag benchmark garment: " + dressed.model().vertexCount + " vertices");
    }

    /** Ends the solver threads. */
    @TearDown(Level.Trial)
    public void tearDown() {
        team.close();
    }

    /** Back to the dressed garment, grabbed at the centre front. */
    @Setup(Level.Iteration)
    public void reset() {
        state.copyFrom(dressed.state());
        dragger.grab(state, grabbed, DragMode.SURFACE, PinMode.ATTENUATED);
    }

    /** @return the number of cloth vertices */
    public int vertices() {
        return dressed.model().vertexCount;
    }

    /** @return the state (so the work is not dead code) */
    @Benchmark
    public ClothState event() {
        dragger.moveBy(state, 0, sign * STEP, 0);
        sign = -sign;
        return state;
    }

    /** @return the state after the propagation part of an event alone */
    @Benchmark
    public ClothState propagation() {
        dragger.propagate(state, 0, sign * STEP, 0);
        sign = -sign;
        return state;
    }

    /** @return the state after the relaxation part of an event alone */
    @Benchmark
    public ClothState relaxation() {
        relaxer.relax(state, Dragger.DEFAULT_RELAX_ITERATIONS);
        return state;
    }

    /** @return the tree (so the work is not dead code) */
    @Benchmark
    public DependencyTree grab() {
        return dragger.grab(state, grabbed, DragMode.SURFACE, PinMode.ATTENUATED);
    }
}
