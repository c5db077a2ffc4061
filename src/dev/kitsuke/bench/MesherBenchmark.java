package dev.kitsuke.bench;

import dev.kitsuke.pattern.DefaultPatterns;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.PatternMesher;
import dev.kitsuke.pattern.Piece;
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
import org.openjdk.jmh.annotations.Warmup;

/**
 * Meshing the default T-shirt's front piece (0.20 m^2): about 4.6k triangles at 1 cm, about 9.4k at
 * 7 mm, the size the 50 ms target is set for; and the whole welded T-shirt at 1 cm (about 12k).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 5, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class MesherBenchmark {
    /** Target edge length, metres. */
    @Param({"0.01", "0.007"})
    public double edgeLength;

    private Piece front;

    /** Builds the pattern once. */
    @Setup
    public void setup() {
        front = DefaultPatterns.tshirt().pieces().get(DefaultPatterns.FRONT);
    }

    /** @return the front piece's mesh */
    @Benchmark
    public PatternMesh front() {
        return PatternMesher.mesh(front, edgeLength);
    }

    /** @return the whole T-shirt's welded mesh */
    @Benchmark
    public PatternMesh tshirt() {
        return PatternMesher.mesh(DefaultPatterns.tshirt(), edgeLength);
    }
}
