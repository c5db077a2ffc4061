package dev.kitsuke.bench;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.GridCloth;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.cloth.Relaxer;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.mesh.TriMesh;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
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
 * One relaxation iteration with collision (tracker, cloth offset, bones) of a {@value #VERTICES}-vertex
 * cloth on the default body, on one thread or on as many as the window uses ({@code threads}): a tube of 200 x 50 vertices around the trunk from waist to
 * chest, settled on the body first so that its vertices touch it as a dressed garment's do. Each
 * measurement iteration starts again from the settled state so gravity does not carry the tube away.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
public class RelaxBenchmark {
    /** Cloth vertices in the benchmark. */
    public static final int VERTICES = 200 * 50;
    /** The default body inside the jar. */
    public static final String DEFAULT_BODY = "models/makehuman-default-apose.obj";

    /** Solver threads: "1", or "all" as the window has them. */
    @Param({"1", "all"})
    public String threads;
    private SolverThreads team;
    private Relaxer relaxer;
    private ClothState settled;
    private ClothState state;

    /** Loads the body, fits bones, builds and settles the tube. */
    @Setup(Level.Trial)
    public void setUp() {
        TriMesh mesh = defaultBody();
        Body body = new Body(mesh);
        float h = mesh.bounds(new float[6])[4];
        GridCloth tube = GridCloth.aroundBand(mesh, 0.62f * h, 0.70f * h, 200, 50, 1.03f, 1.0f);
        team = SolverThreads.of(threads);
        relaxer = new Relaxer(tube.model(), body, BoneSet.fit(body), RelaxParams.defaults(), team);
        settled = ClothState.of(tube.model(), tube.pos());
        relaxer.relax(settled, 200);
        state = settled.copy();
    }

    /** Ends the solver threads. */
    @TearDown(Level.Trial)
    public void tearDown() {
        team.close();
    }

    /** Back to the settled tube. */
    @Setup(Level.Iteration)
    public void reset() {
        state.copyFrom(settled);
    }

    /**
     * @return the state (so the work is not dead code)
     */
    @Benchmark
    public ClothState iteration() {
        relaxer.iterate(state);
        return state;
    }

    /** @return the default body mesh from the class path, metres */
    static TriMesh defaultBody() {
        try (InputStream in = RelaxBenchmark.class.getClassLoader().getResourceAsStream(DEFAULT_BODY)) {
            if (in == null) throw new IllegalStateException(DEFAULT_BODY + " is not on the class path");
            return ObjReader.read(in.readAllBytes(), DEFAULT_BODY).mesh();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }
}
