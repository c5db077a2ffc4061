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
            doc.put("millis", ms);
            doc.put("metrics", r.metrics());
            doc.put("pictures", r.pictures());
            AtomicFiles.write(dir.resolve(r.id() + ".json"), (json.writeValueAsString(doc) + "\n").getBytes(StandardCharsets.UTF_8));
            progress.printf(Locale.ROOT, "%-6s %-5s %6.1f s  %s%n", r.id(), r.asPaper() ? "as" : "NOT", ms / 1000.0, r.title());
            progress.flush();
        }
        long total = (System.nanoTime() - start) / 1_000_000;
        AtomicFiles.write(dir.resolve("index.html"), IndexPage.html(reports, lab.settings(), total).getBytes(StandardCharsets.UTF_8));
        return reports;
    }
}
