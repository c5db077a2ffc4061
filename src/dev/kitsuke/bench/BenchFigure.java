package dev.kitsuke.bench;

import java.util.Map;

/**
 * A named figure derived from benchmark scores: the time of {@code benchmark}, divided by the time of
 * {@code per} when it is not null (a speed-up), and by {@code divisor} (e.g. a vertex count).
 *
 * @param name        the figure's name in the JSON output (camelCase)
 * @param unit        the figure's unit
 * @param benchmark   fully qualified benchmark method, e.g. {@code dev.kitsuke.bench.RelaxBenchmark.iteration}
 * @param per         fully qualified benchmark whose time divides, or null
 * @param divisor     a constant that divides (1 for none)
 * @param description what the figure says, for the table
 */
public record BenchFigure(String name, String unit, String benchmark, String per, double divisor, String description) {
    /**
     * @param nanos benchmark name to time per operation in nanoseconds
     * @return the figure, or null when a benchmark it needs did not run
     */
    public Double value(Map<String, Double> nanos) {
        Double t = nanos.get(benchmark);
        if (t == null) return null;
        double v = t / divisor;
        if (per != null) {
            Double d = nanos.get(per);
            if (d == null || d == 0) return null;
            v /= d;
        }
        return v;
    }
}
