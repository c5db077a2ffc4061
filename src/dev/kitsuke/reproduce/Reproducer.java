package dev.kitsuke.reproduce;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import dev.kitsuke.io.AtomicFiles;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Runs figures and writes, into one folder, {@code figN.json} for each (its claim, finding, whether it
 * goes the paper's way, metrics and pictures), the pictures, and {@code index.html}.
 */
public final class Reproducer {
    private Reproducer() {
    }

    /**
     * The verdicts in words: {@code 3 figures: 1 as the paper says, 1 not (all) the paper's way, 1 not judged (nothing drawn)}.
     *
     * @param reports the reports
     * @return the summary, without the parts that count none (but always the figures the paper's way)
     */
    public static String summary(List<FigureReport> reports) {
        long as = 0, not = 0, unjudged = 0;
        for (FigureReport r : reports) {
            if (!r.judged()) unjudged++;
            else if (r.asPaper()) as++;
            else not++;
        }
        StringBuilder s = new StringBuilder().append(reports.size()).append(reports.size() == 1 ? " figure: " : " figures: ")
                .append(as).append(" as the paper says");
        if (not > 0) s.append(", ").append(not).append(" not (all) the paper's way");
        if (unjudged > 0) s.append(", ").append(unjudged).append(" not judged (nothing drawn: its claim is its picture)");
        return s.toString();
    }

    /**
     * @param figures  the figures, in order
     * @param lab      the lab (its pictures write into {@code dir})
     * @param dir      the output folder (it must exist)
     * @param progress one line per figure as it finishes
     * @return the reports
     * @throws IOException when a file cannot be written
     */
    public static List<FigureReport> run(List<Figure> figures, Lab lab, Path dir, PrintWriter progress) throws IOException {
        long start = System.nanoTime();
        List<FigureReport> reports = new ArrayList<>();
        ObjectMapper json = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        for (Figure f : figures) {
            long t = System.nanoTime();
            FigureReport r = f.run(lab);
            reports.add(r);
            long ms = (System.nanoTime() - t) / 1_000_000;
            Map<String, Object> doc = new LinkedHashMap<>();
            doc.put("figure", r.id());
            doc.put("title", r.title());
            doc.put("claim", r.claim());
            doc.put("finding", r.finding());
            doc.put("asPaper", r.asPaper());
            doc.put("judged", r.judged());
            doc.put("millis", ms);
            doc.put("metrics", r.metrics());
            doc.put("pictures", r.pictures());
            AtomicFiles.write(dir.resolve(r.id() + ".json"), (json.writeValueAsString(doc) + "\n").getBytes(StandardCharsets.UTF_8));
            progress.printf(Locale.ROOT, "%-6s %-8s %6.1f s  %s%n", r.id(), r.verdict(), ms / 1000.0, r.title());
            progress.flush();
        }
        long total = (System.nanoTime() - start) / 1_000_000;
        AtomicFiles.write(dir.resolve("index.html"), IndexPage.html(reports, lab.settings(), total).getBytes(StandardCharsets.UTF_8));
        return reports;
    }
}
