package dev.kitsuke.cli;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.render.GlUnavailableException;
import dev.kitsuke.reproduce.Figure;
import dev.kitsuke.reproduce.FigureReport;
import dev.kitsuke.reproduce.Figures;
import dev.kitsuke.reproduce.Lab;
import dev.kitsuke.reproduce.Pictures;
import dev.kitsuke.reproduce.ReproduceSettings;
import dev.kitsuke.reproduce.Reproducer;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code kitsuke reproduce --out DIR [--figure N] [--quick] [--no-pictures]}: runs the paper's figures
 * headless ({@link Figures}) and writes {@code figN.json}, the pictures and {@code index.html} into DIR.
 * Without OpenGL it says so on stderr and writes the numbers without pictures.
 */
@Command(name = "reproduce", mixinStandardHelpOptions = true,
        description = "Reproduce the paper's figures headless: pictures, figN.json and index.html in DIR.")
public final class ReproduceCommand implements Callable<Integer> {
    @Option(names = "--out", required = true, paramLabel = "DIR", description = "the folder to write into (made when missing)")
    Path out;

    @Option(names = "--figure", paramLabel = "N", description = "only the figure covering paper figure N (1-15)")
    Integer figure;

    @Option(names = "--quick", description = "coarse garments and small pictures, as the tests use (seconds, not minutes)")
    boolean quick;

    @Option(names = "--no-pictures", description = "numbers only, no OpenGL needed")
    boolean noPictures;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        List<Figure> figures = Figures.all();
        if (figure != null) {
            Figure f = Figures.covering(figure);
            if (f == null) throw new BadInputException("--figure", "the paper has figures 1 to 15, not " + figure);
            figures = List.of(f);
        }
        if (Files.exists(out) && !Files.isDirectory(out)) throw new BadInputException(out.toString(), "is a file, not a folder");
        try {
            Files.createDirectories(out);
        } catch (IOException e) {
            throw FileFaults.writingFolder(out, e);
        }
        PrintWriter err = spec.commandLine().getErr();
        ReproduceSettings settings = quick ? ReproduceSettings.quick() : ReproduceSettings.full();
        Pictures pictures = null;
        if (!noPictures) {
            try {
                pictures = Pictures.open(out, settings.width(), settings.height());
            } catch (GlUnavailableException e) {
                err.println("warning: no OpenGL (" + e.getMessage() + "): writing the numbers without pictures");
            }
        }
        long start = System.nanoTime();
        List<FigureReport> reports;
        try (Pictures p = pictures) {
            Lab lab = new Lab(settings, p);
            // the figures report wrap times: time warm code (the quick run reports none worth it)
            if (!quick) lab.warmUp();
            reports = Reproducer.run(figures, lab, out, spec.commandLine().getOut());
        }
        spec.commandLine().getOut().println(String.format(Locale.ROOT, "%s: %s; in %.1f s; open %s",
                out, Reproducer.summary(reports), (System.nanoTime() - start) / 1e9, out.resolve("index.html")));
        return 0;
    }
}
