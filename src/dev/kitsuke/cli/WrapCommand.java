package dev.kitsuke.cli;

import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.io.OutputFolder;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.GlUnavailableException;
import dev.kitsuke.render.PngCapture;
import dev.kitsuke.render.Renderer;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.scenario.Dressed;
import dev.kitsuke.scenario.Scenario;
import dev.kitsuke.scenario.ScenarioInputs;
import dev.kitsuke.scenario.ScenarioMetrics;
import dev.kitsuke.scenario.ScenarioOutputs;
import dev.kitsuke.scenario.ScenarioReader;
import dev.kitsuke.scenario.ScenarioRunner;
import dev.kitsuke.scenario.StepRunner;
import dev.kitsuke.wrap.UnstrokedPieceCheck;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapResult;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code kitsuke wrap SCENARIO.json --out DIR [--png]}: dresses a scenario's body headless and writes
 * {@code garment.obj}, {@code metrics.json} and, with {@code --png}, {@code front.png} and {@code back.png}.
 * Every input is read and checked before anything is written, and the files appear in DIR together
 * ({@link OutputFolder}): bad input (status 2) or no OpenGL for {@code --png} (status 3) leaves DIR as it was.
 */
@Command(name = "wrap", mixinStandardHelpOptions = true,
        description = "Wrap a scenario's pattern onto its body; write garment.obj, metrics.json (and front/back PNGs).")
public final class WrapCommand implements Callable<Integer> {
    /** Exit status when the wrap itself fails (a solver fault, not the input's). */
    public static final int EXIT_SOLVER_FAULT = 1;

    @Parameters(paramLabel = "SCENARIO.json", description = "the scenario (JSON, format version 1)")
    Path scenario;

    @Option(names = "--out", required = true, paramLabel = "DIR", description = "the folder to write into (made when missing)")
    Path out;

    @Option(names = "--png", description = "also render front.png and back.png (body and garment, no display needed)")
    boolean png;

    @Option(names = "--width", defaultValue = "800", description = "PNG width in pixels (default: ${DEFAULT-VALUE})")
    int width;

    @Option(names = "--height", defaultValue = "1000", description = "PNG height in pixels (default: ${DEFAULT-VALUE})")
    int height;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        if (width < 16 || width > 8192) throw new BadInputException("--width", "must be 16..8192, got " + width);
        if (height < 16 || height > 8192) throw new BadInputException("--height", "must be 16..8192, got " + height);
        PrintWriter err = spec.commandLine().getErr();
        Scenario s = ScenarioReader.read(scenario);
        // refuse an unusable DIR, and find out whether there is GL, before the wrap's work
        OutputFolder.check(out);
        ScenarioInputs inputs = ScenarioRunner.load(s);
        Renderer renderer = null;
        if (png) {
            try {
                renderer = Renderer.open();
            } catch (GlUnavailableException e) {
                err.println("kitsuke wrap: no OpenGL for --png: " + e.getMessage());
                return RenderCommand.EXIT_NO_GL;
            }
        }
        try (Renderer r = renderer; SolverThreads threads = SolverThreads.ofProcessors()) {
            // the steps (pins, drags, relaxation, wraps again) change the garment; the figures are the garment's after them
            WrapResult wrapped = ScenarioRunner.wrap(inputs, WrapListener.NONE, threads);
            // of the wrap itself: a drag in the steps may stretch a piece on purpose
            String twisted = UnstrokedPieceCheck.hint(inputs.request().pattern(), wrapped);
            Dressed dressed = StepRunner.run(inputs, wrapped, threads);
            WrapResult result = dressed.garment();
            ScenarioMetrics m = ScenarioMetrics.of(inputs, dressed);
            // the steps after the wrap may have changed that: check the garment as it will be written
            int nan = ScenarioOutputs.nonFinite(result.state().pos);
            if (nan > 0) {
                err.println("kitsuke wrap: the garment has " + nan + " vertices that are not finite; nothing written");
                return EXIT_SOLVER_FAULT;
            }
            try (OutputFolder folder = OutputFolder.stage(out)) {
                ScenarioOutputs.write(inputs, dressed, folder.staging());
                if (r != null) render(r, inputs, result, folder);
                folder.commit();
                // pictures of an earlier run beside this run's garment would show another garment
                if (r == null) {
                    Files.deleteIfExists(out.resolve("front.png"));
                    Files.deleteIfExists(out.resolve("back.png"));
                }
            } catch (IOException e) {
                throw FileFaults.writingFolder(out, e);
            }
            // warnings only once the wrap has worked: a refusal is one line
            printWarnings(err, inputs, twisted, dressed);
            spec.commandLine().getOut().println(String.format(Locale.ROOT,
                    "%s: %d triangles in %d ms%s; %d penetrating, %d crossing, %d flipped; strain max %.2f %%, mean %.2f %%%s",
                    out, m.clothTriangles(), m.wrapMillis(), stepsDone(dressed.steps().size()), m.penetratingVertices(), m.crossingEdges(),
                    m.flippedTriangles(), 100 * m.maxStrain(), 100 * m.meanStrain(), m.meetsQualityBars() ? "" : " (quality bars not met)"));
        }
        return 0;
    }

    /**
     * Prints a dressed scenario's warnings, as {@code kitsuke wrap} and {@code kitsuke export} give them: the
     * inputs', the wrap's hint on pieces without a stroke, then the steps' (named by the scenario file).
     *
     * @param twisted the wrap's {@link UnstrokedPieceCheck#hint}, or null
     */
    static void printWarnings(PrintWriter err, ScenarioInputs inputs, String twisted, Dressed dressed) {
        for (String w : inputs.warnings()) err.println("warning: " + w);
        if (twisted != null) err.println("warning: " + twisted);
        for (String w : dressed.warnings()) err.println("warning: " + inputs.scenario().file() + ": " + w);
    }

    /** What the summary's figures follow besides the wrap: {@code ", after 2 steps"}, or nothing. */
    private static String stepsDone(int n) {
        return n == 0 ? "" : ", after " + n + (n == 1 ? " step" : " steps");
    }

    /** Front and back views of body and garment, in metres, framed on the body. */
    private void render(Renderer r, ScenarioInputs inputs, WrapResult result, OutputFolder folder) throws IOException {
        r.setBody(inputs.body().mesh());
        r.setCloth(result.model().tri, result.state().pos);
        Camera camera = new Camera();
        camera.frame(inputs.body().mesh().bounds(new float[6]));
        camera.preset(ViewPreset.FRONT);
        PngCapture.write(r.renderImage(camera, width, height), folder.file("front.png"));
        camera.preset(ViewPreset.BACK);
        PngCapture.write(r.renderImage(camera, width, height), folder.file("back.png"));
    }
}
