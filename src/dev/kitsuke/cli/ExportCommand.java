package dev.kitsuke.cli;

import dev.kitsuke.body.Body;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.export.ExportScene;
import dev.kitsuke.export.ExportTarget;
import dev.kitsuke.export.GarmentSurface;
import dev.kitsuke.export.GltfExporter;
import dev.kitsuke.export.ImageSize;
import dev.kitsuke.export.ObjExporter;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.ObjFile;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.pattern.io.SvgPatternWriter;
import dev.kitsuke.project.BodyRef;
import dev.kitsuke.project.GarmentState;
import dev.kitsuke.project.Project;
import dev.kitsuke.project.ProjectBodyLoader;
import dev.kitsuke.project.ProjectReader;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.GlUnavailableException;
import dev.kitsuke.render.PngCapture;
import dev.kitsuke.render.Renderer;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.scenario.Dressed;
import dev.kitsuke.scenario.ScenarioInputs;
import dev.kitsuke.scenario.ScenarioOutputs;
import dev.kitsuke.scenario.ScenarioReader;
import dev.kitsuke.scenario.ScenarioRunner;
import dev.kitsuke.scenario.StepRunner;
import dev.kitsuke.wrap.UnstrokedPieceCheck;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapResult;
import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code kitsuke export INPUT --obj F | --glb F | --png F [--size WxH] | --svg F}: writes the garment as
 * OBJ + MTL, body and garment as glTF binary, a picture of body and garment, or the pattern as SVG; any
 * of them together. INPUT is a project ({@code .kitsuke}: its body, its garment as saved, its pattern) or a
 * scenario ({@code .json}, wrapped first with its steps as {@code kitsuke wrap} does). Every argument is
 * checked, and the wrap done, before anything is written; each file is written atomically. The garment
 * OBJ is in the body file's unit, so it lies on that file's body; glTF is in metres.
 */
@Command(name = "export", mixinStandardHelpOptions = true,
        description = "Export a dressed scene: garment OBJ + MTL, body and garment glTF (.glb), a PNG, the pattern SVG.")
public final class ExportCommand implements Callable<Integer> {
    @Parameters(paramLabel = "INPUT", description = "a project (.kitsuke), or a scenario (.json, format version 1) wrapped first")
    Path input;

    @Option(names = "--obj", paramLabel = "FILE.obj", description = "the garment, with FILE.mtl beside it (vt: pattern coordinates, metres)")
    Path obj;

    @Option(names = "--glb", paramLabel = "FILE.glb", description = "body and garment as glTF 2.0 binary (metres)")
    Path glb;

    @Option(names = "--png", paramLabel = "FILE.png", description = "a picture of body and garment (no display needed)")
    Path png;

    @Option(names = "--size", defaultValue = "800x1000", paramLabel = "WxH", description = "the picture's size in pixels (default: ${DEFAULT-VALUE})")
    String size;

    @Option(names = "--view", paramLabel = "front|back|side", converter = RenderCommand.ViewConverter.class,
            description = "where the picture looks from (default: a project's saved view, else front)")
    ViewPreset view;

    @Option(names = "--svg", paramLabel = "FILE.svg", description = "the pattern, laid out as in the editor (millimetres)")
    Path svg;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() {
        if (obj == null && glb == null && png == null && svg == null) {
            throw new BadInputException("export", "nothing to write: give --obj, --glb, --png or --svg");
        }
        if (obj != null) ExportTarget.check(obj, ".obj", "--obj");
        if (glb != null) ExportTarget.check(glb, ".glb", "--glb");
        if (png != null) ExportTarget.check(png, ".png", "--png");
        if (svg != null) ExportTarget.check(svg, ".svg", "--svg");
        for (Path target : new Path[] {obj, glb, png, svg}) {
            if (target != null) FileFaults.checkWritable(target);
        }
        ImageSize pixels = ImageSize.parse(size, "--size");
        PrintWriter err = spec.commandLine().getErr();
        Renderer renderer = null;
        String name = input.getFileName() == null ? "" : input.getFileName().toString().toLowerCase(Locale.ROOT);
        boolean project = name.endsWith(Project.EXTENSION);
        if (!project && !name.endsWith(".json")) throw new BadInputException(input.toString(), "not a project (.kitsuke) or a scenario (.json)");
        ExportScene opened = project ? open() : null;
        ScenarioInputs inputs = project ? null : ScenarioRunner.load(ScenarioReader.read(input));
        if (png != null) {
            try {
                renderer = Renderer.open();
            } catch (GlUnavailableException e) {
                err.println("kitsuke export: no OpenGL for --png: " + e.getMessage());
                return RenderCommand.EXIT_NO_GL;
            }
        }
        PrintWriter out = spec.commandLine().getOut();
        try (Renderer r = renderer) {
            ExportScene scene = project ? opened : dress(inputs);
            if (scene == null) {
                err.println("kitsuke export: the wrap left vertices that are not finite; nothing written");
                return WrapCommand.EXIT_SOLVER_FAULT;
            }
            if (obj != null) {
                if (scene.garment() == null) throw new BadInputException("--obj", "there is no garment to export");
                FileFaults.write(obj, () -> ObjExporter.write(scene.garment(), obj, scene.bodyUnit()));
                out.println(String.format(Locale.ROOT, "%s (+ %s): %d vertices, %d triangles", obj, ObjExporter.mtlFor(obj).getFileName(),
                        scene.garment().vertexCount(), scene.garment().triangleCount()));
            }
            if (glb != null) {
                FileFaults.write(glb, () -> GltfExporter.write(scene.body(), scene.garment(), glb));
                out.println(glb + ": body" + (scene.garment() != null ? " and garment" : ""));
            }
            if (r != null) {
                r.setBody(scene.body());
                if (scene.garment() != null) r.setCloth(scene.garment().tri(), scene.garment().pos());
                Camera camera = new Camera();
                camera.frame(scene.body().bounds(new float[6]));
                boolean saved = view == null && scene.camera() != null;
                if (saved) {
                    camera.setPose(scene.camera());
                } else {
                    camera.preset(view == null ? ViewPreset.FRONT : view);
                }
                BufferedImage image = r.renderImage(camera, pixels.width(), pixels.height());
                FileFaults.write(png, () -> PngCapture.write(image, png));
                out.println(png + ": " + pixels + ", " + (saved ? "the saved view" : (view == null ? ViewPreset.FRONT : view).name().toLowerCase(Locale.ROOT)));
            }
            if (svg != null) {
                FileFaults.write(svg, () -> SvgPatternWriter.write(scene.pattern(), svg));
                out.println(svg + ": " + scene.pattern().pieces().size() + " pieces");
            }
        }
        return 0;
    }

    /** Reads the project and loads its body; its garment as saved. */
    private ExportScene open() {
        Project p = ProjectReader.read(input);
        List<String> warnings = new ArrayList<>();
        Body body = ProjectBodyLoader.load(p.body(), input, warnings);
        for (String w : warnings) spec.commandLine().getErr().println("warning: " + w);
        GarmentState g = p.garment();
        GarmentSurface garment = g == null ? null : GarmentSurface.of(g.model().tri, g.positions(), g.triPiece(), g.cornerUv(), g.pattern());
        return new ExportScene(body.mesh(), fileUnit(p.body()), garment, p.pattern(), p.camera() == null ? null : p.camera().toArray());
    }

    /** The unit of the project's body file, read again to detect it when the project says auto. */
    private LengthUnit fileUnit(BodyRef ref) {
        if (ref.units() != LengthUnit.AUTO || ref.kind() == BodyRef.Kind.DEFAULT) return ref.units() == LengthUnit.AUTO ? LengthUnit.M : ref.units();
        ObjFile raw = ref.kind() == BodyRef.Kind.EMBEDDED ? ObjReader.read(ref.obj().getBytes(StandardCharsets.UTF_8), input + " (embedded body)")
                : ObjReader.read(ref.resolve(input));
        return LengthUnit.detect(raw.mesh());
    }

    /** Dresses the scenario's body (its wrap, then its steps); null when that left positions that are not finite. */
    private ExportScene dress(ScenarioInputs inputs) {
        Dressed dressed;
        String twisted;
        try (SolverThreads threads = SolverThreads.ofProcessors()) {
            WrapResult wrapped = ScenarioRunner.wrap(inputs, WrapListener.NONE, threads);
            // of the wrap itself, as kitsuke wrap says it: a drag in the steps may stretch a piece on purpose
            twisted = UnstrokedPieceCheck.hint(inputs.request().pattern(), wrapped);
            dressed = StepRunner.run(inputs, wrapped, threads);
        }
        WrapResult result = dressed.garment();
        if (ScenarioOutputs.nonFinite(result.state().pos) > 0) return null;
        WrapCommand.printWarnings(spec.commandLine().getErr(), inputs, twisted, dressed);
        GarmentSurface g = GarmentSurface.of(result.model().tri, result.state().pos, result.triPiece(), result.cornerUv(), dressed.pattern());
        return new ExportScene(inputs.body().mesh(), inputs.bodyUnit(), g, dressed.pattern(), null);
    }
}
