package dev.kitsuke.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import dev.kitsuke.bench.BenchFigure;
import dev.kitsuke.bench.BenchFigures;
import dev.kitsuke.bench.BenchRunner;
import dev.kitsuke.io.AtomicFiles;
import dev.kitsuke.io.BadInputException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.regex.Pattern;
import java.util.regex.PatternSyntaxException;
import org.openjdk.jmh.runner.RunnerException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code kitsuke bench [--quick] [--include REGEX] [--json FILE]}: runs the JMH benchmarks in the jar,
 * prints a table of the named figures and raw scores, then one JSON object
 * {@code {"figures": {name: value}, "units": {name: unit}, "benchmarks": {name: {score, error, unit}}}}.
 * JMH's progress goes to stderr. Exit status 2, naming the benchmarks there are, when --include matches none;
 * exit status 1, with one line on stderr, when JMH cannot run (another
 * JMH run holds its lock in the temporary folder, or a benchmark fails).
 */
@Command(name = "bench", mixinStandardHelpOptions = true,
        description = "Run the JMH benchmarks; print the figures (e.g. relaxNsPerVertex, trackerSpeedup) as a table and JSON.")
public final class BenchCommand implements Callable<Integer> {
    @Spec
    private CommandSpec spec;

    @Option(names = "--quick", description = "1 fork, short warm-up and measurement (noisy)")
    private boolean quick;

    @Option(names = "--include", paramLabel = "REGEX", description = "only benchmarks whose name matches (default: all)")
    private String include = ".*";

    @Option(names = "--json", paramLabel = "FILE", description = "also write the JSON to FILE")
    private Path json;

    private static String firstLine(String s) {
        if (s == null) return "benchmark run failed";
        int nl = s.indexOf('\n');
        return nl < 0 ? s : s.substring(0, nl);
    }

    @Override
    public Integer call() throws Exception {
        try {
            Pattern.compile(include);
        } catch (PatternSyntaxException e) {
            throw new BadInputException("--include", "not a regular expression: " + e.getDescription());
        }
        // JMH says only that the run failed when nothing matches: say what there is, before any run
        if (BenchRunner.matching(include).isEmpty()) {
            throw new BadInputException("--include", "no benchmark matches '" + include + "' (benchmarks: "
                    + String.join(", ", BenchRunner.matching(".*")) + ")");
        }
        BenchRunner.Report r;
        try {
            r = BenchRunner.run(quick, include, System.err);
        } catch (RunnerException e) {
            // e.g. another JMH run holds its lock, or a benchmark failed: say so on one line
            spec.commandLine().getErr().println("bench: " + firstLine(e.getMessage()));
            return 1;
        }
        PrintWriter out = spec.commandLine().getOut();
        out.printf("%-22s %14s  %-10s %s%n", "figure", "value", "unit", "what");
        Map<String, Object> units = new LinkedHashMap<>();
        for (BenchFigure f : BenchFigures.ALL) {
            Double v = r.figures().get(f.name());
            if (v == null) continue;
            out.printf("%-22s %14.3f  %-10s %s%n", f.name(), v, f.unit(), f.description());
            units.put(f.name(), f.unit());
        }
        out.println();
        out.printf("%-55s %14s %12s  %s%n", "benchmark", "score", "error", "unit");
        Map<String, Object> raw = new LinkedHashMap<>();
        for (Map.Entry<String, Object[]> e : r.scores().entrySet()) {
            Object[] s = e.getValue();
            out.printf("%-55s %14.3f %12.3f  %s%n", e.getKey(), (Double) s[0], (Double) s[1], s[2]);
            Map<String, Object> one = new LinkedHashMap<>();
            one.put("score", s[0]);
            one.put("error", Double.isNaN((Double) s[1]) ? null : s[1]);
            one.put("unit", s[2]);
            raw.put(e.getKey(), one);
        }
        Map<String, Object> doc = new LinkedHashMap<>();
        doc.put("quick", quick);
        doc.put("figures", r.figures());
        doc.put("units", units);
        doc.put("benchmarks", raw);
        ObjectMapper mapper = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        String text = mapper.writeValueAsString(doc);
        out.println();
        out.println(text);
        out.flush();
        if (json != null) AtomicFiles.write(json, (text + "\n").getBytes(java.nio.charset.StandardCharsets.UTF_8));
        return 0;
    }
}
