package dev.kitsuke.bench;

import java.io.OutputStream;
import java.io.PrintStream;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import org.openjdk.jmh.infra.BenchmarkParams;
import org.openjdk.jmh.results.Result;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.BenchmarkList;
import org.openjdk.jmh.runner.BenchmarkListEntry;
import org.openjdk.jmh.runner.Runner;
import org.openjdk.jmh.runner.RunnerException;
import org.openjdk.jmh.runner.options.ChainedOptionsBuilder;
import org.openjdk.jmh.runner.options.OptionsBuilder;
import org.openjdk.jmh.runner.options.TimeValue;
import org.openjdk.jmh.runner.options.VerboseMode;
import org.openjdk.jmh.runner.format.OutputFormat;
import org.openjdk.jmh.runner.format.OutputFormatFactory;

/** Runs the JMH benchmarks in the class path through JMH's Runner API, one thread each. */
public final class BenchRunner {
    /**
     * What a run measured.
     *
     * @param scores  benchmark name (with its parameters, {@link #key}) to [score, error, unit] as JMH reports it
     * @param nanos   benchmark name to time per operation in nanoseconds
     * @param figures figure name to value ({@link BenchFigures}), only those whose benchmarks ran
     */
    public record Report(Map<String, Object[]> scores, Map<String, Double> nanos, Map<String, Double> figures) {
    }

    private static final String PACKAGE = BenchRunner.class.getPackageName() + ".";

    private BenchRunner() {
    }

    /**
     * The benchmarks in the class path whose name JMH's {@code include} finds, as {@link #run} would run
     * them, without running any.
     *
     * @param include regular expression over benchmark names (found anywhere in {@code dev.kitsuke.bench.Class.method})
     * @return their names without the package ({@code DragBenchmark.event}), sorted, each once
     */
    public static List<String> matching(String include) {
        OutputFormat silent = OutputFormatFactory.createFormatInstance(new PrintStream(OutputStream.nullOutputStream()), VerboseMode.SILENT);
        Set<String> names = new TreeSet<>();
        for (BenchmarkListEntry e : BenchmarkList.defaultList().find(silent, List.of(include), List.of())) {
            String n = e.getUsername();
            names.add(n.startsWith(PACKAGE) ? n.substring(PACKAGE.length()) : n);
        }
        return List.copyOf(names);
    }

    /**
     * @param quick    1 fork, 2 warm-up and 3 measurement iterations of 1 s (noisy, for a first look);
     *                 otherwise 3 forks, 5 warm-up and 5 measurement iterations of 1 s
     * @param include  regular expression over benchmark names (".*" for all)
     * @param progress where JMH's progress goes
     * @return the report
     * @throws RunnerException when JMH fails (no benchmark matches, a fork dies)
     */
    public static Report run(boolean quick, String include, PrintStream progress) throws RunnerException {
        ChainedOptionsBuilder o = new OptionsBuilder().include(include).threads(1).shouldFailOnError(true);
        if (quick) {
            o.forks(1).warmupIterations(2).measurementIterations(3).warmupTime(TimeValue.seconds(1)).measurementTime(TimeValue.seconds(1));
        } else {
            o.forks(3).warmupIterations(5).measurementIterations(5).warmupTime(TimeValue.seconds(1)).measurementTime(TimeValue.seconds(1));
        }
        Runner runner = new Runner(o.build(), OutputFormatFactory.createFormatInstance(progress, VerboseMode.NORMAL));
        Collection<RunResult> results = runner.run();
        Map<String, Object[]> scores = new TreeMap<>();
        Map<String, Double> nanos = new TreeMap<>();
        for (RunResult r : results) {
            String name = key(r.getParams());
            Result<?> p = r.getPrimaryResult();
            scores.put(name, new Object[] {p.getScore(), p.getScoreError(), p.getScoreUnit()});
            Double ns = toNanos(p.getScore(), p.getScoreUnit());
            if (ns != null) nanos.put(name, ns);
        }
        Map<String, Double> figures = new LinkedHashMap<>();
        for (BenchFigure f : BenchFigures.ALL) {
            Double v = f.value(nanos);
            if (v != null) figures.put(f.name(), v);
        }
        return new Report(scores, nanos, figures);
    }

    /**
     * @param p a run's parameters
     * @return the benchmark's name, with {@code :name=value,...} of its {@code @Param}s when it has any, so
     *         that the runs of one benchmark with different parameters keep their own scores
     */
    static String key(BenchmarkParams p) {
        StringBuilder s = new StringBuilder(p.getBenchmark());
        String sep = ":";
        for (String k : p.getParamsKeys()) {
            s.append(sep).append(k).append('=').append(p.getParam(k));
            sep = ",";
        }
        return s.toString();
    }

    /**
     * @param score a JMH score
     * @param unit  its unit: time per operation ("ns/op", "us/op", "ms/op", "s/op") or operations per time
     * @return nanoseconds per operation, or null for another unit
     */
    static Double toNanos(double score, String unit) {
        String[] parts = unit.split("/");
        if (parts.length != 2) return null;
        if (parts[1].equals("op")) {
            Double s = secondsOf(parts[0]);
            return s == null ? null : score * s * 1e9;
        }
        if (parts[0].equals("ops")) {
            Double s = secondsOf(parts[1]);
            return s == null || score == 0 ? null : s * 1e9 / score;
        }
        return null;
    }

    private static Double secondsOf(String u) {
        switch (u) {
            case "ns": return 1e-9;
            case "us": return 1e-6;
            case "ms": return 1e-3;
            case "s": return 1.0;
            case "min": return 60.0;
            default: return null;
        }
    }
}
