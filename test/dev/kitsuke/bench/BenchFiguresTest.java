package dev.kitsuke.bench;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.HashSet;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;

class BenchFiguresTest {
    @Test
    void figuresComeFromTheirBenchmarks() {
        Map<String, Double> ns = Map.of(
                "dev.kitsuke.bench.RelaxBenchmark.iteration:threads=1", 800_000.0,
                "dev.kitsuke.bench.RelaxBenchmark.iteration:threads=all", 500_000.0,
                "dev.kitsuke.bench.TrackerBenchmark.exactQuery", 30_000_000.0,
                "dev.kitsuke.bench.TrackerBenchmark.trackerUpdate", 1_500_000.0);
        BenchFigure relax = find("relaxNsPerVertex"), speedup = find("trackerSpeedup"), ms = find("relaxIterationMs");
        // the one-thread figure and the one on the window's threads come from the two parameter values
        assertThat(find("relaxIterationThreadsMs").value(ns)).isCloseTo(0.5, within(1e-12));
        assertThat(relax.value(ns)).isCloseTo(800_000.0 / RelaxBenchmark.VERTICES, within(1e-9));
        assertThat(ms.value(ns)).isCloseTo(0.8, within(1e-12));
        assertThat(speedup.value(ns)).isCloseTo(20.0, within(1e-12));
        // a figure whose benchmark did not run is left out
        assertThat(speedup.value(Map.of("dev.kitsuke.bench.TrackerBenchmark.exactQuery", 1.0))).isNull();
    }

    @Test
    void figureNamesAreUnique() {
        Set<String> names = new HashSet<>();
        for (BenchFigure f : BenchFigures.ALL) assertThat(names.add(f.name())).as(f.name()).isTrue();
    }

    @Test
    void scoresConvertToNanosecondsPerOperation() {
        assertThat(BenchRunner.toNanos(2.5, "us/op")).isCloseTo(2500, within(1e-9));
        assertThat(BenchRunner.toNanos(3, "ms/op")).isCloseTo(3e6, within(1e-6));
        assertThat(BenchRunner.toNanos(4, "ops/us")).isCloseTo(250, within(1e-9));
        assertThat(BenchRunner.toNanos(1, "B/op")).isNull();
    }

    private static BenchFigure find(String name) {
        return BenchFigures.ALL.stream().filter(f -> f.name().equals(name)).findFirst().orElseThrow();
    }
}
