package dev.kitsuke.cli;

import static org.assertj.core.api.Assertions.assertThat;

import de.javagl.jgltf.model.GltfModel;
import de.javagl.jgltf.model.MeshModel;
import de.javagl.jgltf.model.io.GltfModelReader;
import de.javagl.jgltf.model.AccessorModel;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.ObjFile;
import dev.kitsuke.mesh.ObjWriter;
import dev.kitsuke.project.BodyRef;
import dev.kitsuke.project.CameraPose;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.project.GarmentState;
import dev.kitsuke.project.Project;
import dev.kitsuke.project.ProjectWriter;
import dev.kitsuke.project.Settings;
import dev.kitsuke.scenario.ScenarioInputs;
import dev.kitsuke.scenario.ScenarioReader;
import dev.kitsuke.scenario.ScenarioRunner;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapResult;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Stroke2D;
import dev.kitsuke.pattern.io.ImportedPattern;
import dev.kitsuke.pattern.io.PatternFiles;
import dev.kitsuke.render.Palette;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * {@code kitsuke export}, run in-process on a small scenario (one panel down the default body's front):
 * every format at once, read back; a project on a body in centimetres; bad arguments and inputs refused with status 2, one line, nothing written.
 */
class ExportCommandTest {
    private static final Path BODY = Path.of(System.getProperty("user.dir")).resolve("models/makehuman-default-apose.obj");

    @TempDir
    Path dir;
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        return Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
    }

    private Path scenario() throws IOException {
        Files.writeString(dir.resolve("panel.svg"), "<svg xmlns='http://www.w3.org/2000/svg' width='400mm' height='600mm' "
                + "viewBox='0 0 400 600'><path id='panel' d='M 0 0 L 400 0 L 400 600 L 0 600 Z'/></svg>");
        return Files.writeString(dir.resolve("s.json"), ("{ 'body': '" + BODY + "', 'pattern': 'panel.svg', 'edgeLength': 0.025, "
                + "'relaxIterations': 30, 'strokes': [ { 'piece': 'panel', 'pattern': [[200, 100], [200, 500]], "
                + "'body': [[0, 1.30, 0.08], [0, 1.16, 0.124], [0, 1.00, 0.116], [0, 0.92, 0.117]] } ] }").replace('\'', '"'));
    }

    private String[] listing() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            return s.map(f -> f.getFileName().toString()).sorted().toArray(String[]::new);
        }
    }

    /**
     * The default T-shirt, sewn, wrapped by its centre front stroke alone: its back and sleeves come out
     * twisted, and export says which pieces to stroke, as kitsuke wrap does.
     */
    @Test
    void aTwistedWrapIsToldAsKitsukeWrapTellsIt() throws IOException {
        DefaultScene scene = DefaultScene.create();
        Path project = dir.resolve("tshirt" + Project.EXTENSION);
        ProjectWriter.write(new Project(BodyRef.defaultBody(), scene.pattern(), StrokeSet.EMPTY, null, null, null, Settings.defaults()), project);
        ImportedPattern read = PatternFiles.readImported(project, true);
        Stroke2D front = scene.pattern().strokes().get(0);
        StringBuilder pattern = new StringBuilder(), body = new StringBuilder();
        double[] xy = new double[2];
        for (int i = 0; i < front.pointCount(); i++) {
            read.toFile(front.piece(), front.x(i), front.y(i), xy);
            pattern.append(i == 0 ? "" : ", ").append(String.format(Locale.ROOT, "[%f, %f]", xy[0], xy[1]));
        }
        float[] b = scene.bodyStrokes().get(0);
        for (int i = 0; i < b.length; i += 3) body.append(i == 0 ? "" : ", ").append(String.format(Locale.ROOT, "[%f, %f, %f]", b[i], b[i + 1], b[i + 2]));
        Path s = Files.writeString(dir.resolve("one.json"), "{ \"body\": \"" + BODY.toString().replace('\\', '/') + "\", \"pattern\": \""
                + project.getFileName() + "\", \"edgeLength\": 0.025, \"relaxIterations\": 60, \"strokes\": [ { \"piece\": \"front\", "
                + "\"pattern\": [" + pattern + "], \"body\": [" + body + "] } ] }");
        assertThat(run("export", s.toString(), "--obj", dir.resolve("g.obj").toString())).as(err.toString()).isZero();
        assertThat(err.toString()).contains("warning: strain up to ").contains("3 pieces reached only through seams, without a stroke: ")
                .contains("'back'").contains("'left sleeve'").contains("'right sleeve'");
    }

    @Test
    void writesEveryFormatFromAScenario() throws IOException {
        Path s = scenario();
        Path outDir = dir.resolve("out");
        int status = run("export", s.toString(), "--obj", outDir.resolve("g.obj").toString(), "--glb", outDir.resolve("g.glb").toString(),
                "--svg", outDir.resolve("p.svg").toString(), "--png", outDir.resolve("v.png").toString(), "--size", "160x200");
        Assumptions.assumeTrue(status != RenderCommand.EXIT_NO_GL, "no OpenGL");
        assertThat(status).as(err.toString()).isZero();
        assertThat(out.toString().lines()).hasSize(4);

        ObjFile obj = ObjReader.read(outDir.resolve("g.obj"));
        assertThat(obj.cornerUv()).isNotNull();
        assertThat(Files.readString(outDir.resolve("g.obj"))).contains("mtllib g.mtl");
        assertThat(Files.readString(outDir.resolve("g.mtl"))).contains("map_Kd fabric.png");
        // the panel hangs on the chest, about 60 cm tall (metres: the body file is in metres)
        float[] b = obj.mesh().bounds(new float[6]);
        assertThat(b[4] - b[1]).isBetween(0.40f, 0.75f);

        GltfModel glb = new GltfModelReader().read(outDir.resolve("g.glb"));
        assertThat(glb.getMeshModels()).extracting(MeshModel::getName).containsExactly("body", "garment");
        // a single piece has no seams: one glTF vertex per cloth vertex
        assertThat(glb.getMeshModels().get(1).getMeshPrimitiveModels().get(0).getAttributes().get("POSITION").getCount())
                .isEqualTo(obj.mesh().vertexCount());

        assertThat(PatternFiles.read(outDir.resolve("p.svg")).pieces()).hasSize(1);

        BufferedImage png = ImageIO.read(outDir.resolve("v.png").toFile());
        assertThat(png.getWidth()).isEqualTo(160);
        assertThat(png.getHeight()).isEqualTo(200);
        int cloth = 0, other = 0;
        for (int y = 0; y < png.getHeight(); y++) {
            for (int x = 0; x < png.getWidth(); x++) {
                int rgb = png.getRGB(x, y) & 0xFFFFFF;
                if (rgb == Palette.BACKGROUND_3D) continue;
                other++;
                // blue-dominant pixels: the cloth's front
                if ((rgb & 0xFF) > ((rgb >> 16) & 0xFF) + 30) cloth++;
            }
        }
        assertThat(other).isGreaterThan(160 * 200 / 20);
        assertThat(cloth).isGreaterThan(50);
    }

    @Test
    void exportsAProjectWithItsGarmentInTheBodyFilesUnits() throws IOException {
        // a project on a body saved in centimetres, with the garment of a wrap (metres inside)
        Path cm = dir.resolve("body-cm.obj");
        ObjWriter.write(ObjReader.read(BODY).mesh().scaled(100), cm, new String[0], null);
        Path file = dir.resolve("shirt.kitsuke");
        WrapResult r = project(file, cm, null);

        assertThat(run("export", file.toString(), "--obj", dir.resolve("g.obj").toString(), "--glb", dir.resolve("g.glb").toString()))
                .as(err.toString()).isZero();
        ObjFile obj = ObjReader.read(dir.resolve("g.obj"));
        assertThat(obj.mesh().vertexCount()).isEqualTo(r.model().vertexCount);
        assertThat(obj.cornerUv()).containsExactly(r.mesh().cornerUv());
        for (int i = 0; i < obj.mesh().pos.length; i++) assertThat(obj.mesh().pos[i]).isEqualTo(r.state().pos[i] * 100f);
        GltfModel glb = new GltfModelReader().read(dir.resolve("g.glb"));
        // glTF in metres: the body 1.6 m tall
        AccessorModel body = glb.getMeshModels().get(0).getMeshPrimitiveModels().get(0).getAttributes().get("POSITION");
        assertThat(body.getMax()[1].floatValue() - body.getMin()[1].floatValue()).isBetween(1.5f, 1.7f);

        // the body file gone: one line naming it, nothing written
        Files.delete(cm);
        err.getBuffer().setLength(0);
        assertThat(run("export", file.toString(), "--svg", dir.resolve("p.svg").toString())).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString()).hasLineCount(1).contains("body-cm.obj");
        assertThat(dir.resolve("p.svg")).doesNotExist();
    }

    /** Wraps the panel scenario and saves it as a project on a body file, with a camera or none; returns the wrap. */
    private WrapResult project(Path file, Path body, CameraPose camera) throws IOException {
        ScenarioInputs inputs = ScenarioRunner.load(ScenarioReader.read(scenario()));
        WrapResult r = ScenarioRunner.wrap(inputs, WrapListener.NONE);
        GarmentState g = GarmentState.of(inputs.request().pattern(), r.mesh(), r.model(), r.state(), r.millis(), r.triPiece(), r.cornerUv());
        ProjectWriter.write(new Project(BodyRef.ofFile(file, body, LengthUnit.AUTO), inputs.request().pattern(), StrokeSet.EMPTY, null, g,
                camera, Settings.defaults()), file);
        return r;
    }

    @Test
    void aProjectsPictureLooksFromItsSavedViewUnlessAnotherIsAsked() throws IOException {
        Camera back = new Camera();
        back.frame(ObjReader.read(BODY).mesh().bounds(new float[6]));
        back.preset(ViewPreset.BACK);
        Path file = dir.resolve("back.kitsuke");
        project(file, BODY, CameraPose.of(back.pose(new float[9])));
        int status = run("export", file.toString(), "--png", dir.resolve("saved.png").toString(), "--size", "120x150");
        Assumptions.assumeTrue(status != RenderCommand.EXIT_NO_GL, "no OpenGL");
        assertThat(status).as(err.toString()).isZero();
        assertThat(out.toString()).contains("the saved view");
        assertThat(run("export", file.toString(), "--png", dir.resolve("back.png").toString(), "--size", "120x150", "--view", "back")).isZero();
        assertThat(run("export", file.toString(), "--png", dir.resolve("front.png").toString(), "--size", "120x150", "--view", "front")).isZero();
        BufferedImage saved = ImageIO.read(dir.resolve("saved.png").toFile()), b = ImageIO.read(dir.resolve("back.png").toFile());
        BufferedImage f = ImageIO.read(dir.resolve("front.png").toFile());
        int sameAsBack = 0, sameAsFront = 0;
        for (int y = 0; y < 150; y++) {
            for (int x = 0; x < 120; x++) {
                if (saved.getRGB(x, y) == b.getRGB(x, y)) sameAsBack++;
                if (saved.getRGB(x, y) == f.getRGB(x, y)) sameAsFront++;
            }
        }
        assertThat(sameAsBack).isEqualTo(120 * 150);
        assertThat(sameAsFront).isLessThan(120 * 150);
    }

    @ParameterizedTest
    @CsvSource(delimiter = ';', value = {
        "; export: nothing to write",
        "--obj|OUT/g.png; --obj: ",
        "--glb|OUT/g.obj; --glb: ",
        "--png|OUT/v.png|--size|10x10; --size: each side must be 16..8192 pixels",
        "--png|OUT/v.png|--size|big; --size: expected WIDTHxHEIGHT",
        "--svg|OUT; --svg: ",
        "--png|OUT/v.png|--view|top; top",
    })
    void refusesBadArgumentsWithOneLineAndWritesNothing(String args, String message) throws IOException {
        Path s = scenario();
        Files.createDirectory(dir.resolve("OUT.svg"));
        String[] extra = args == null ? new String[0] : args.replace("OUT", dir.resolve("OUT").toString()).split("\\|");
        String[] all = new String[extra.length + 2];
        all[0] = "export";
        all[1] = s.toString();
        System.arraycopy(extra, 0, all, 2, extra.length);
        if (args != null && args.startsWith("--svg")) all[3] = dir.resolve("OUT.svg").toString();
        String[] before = listing();
        assertThat(run(all)).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString()).contains(message.strip()).hasLineCount(1);
        assertThat(listing()).containsExactly(before);
    }

    @Test
    void aTargetWhereNoFileCanBeMadeIsRefusedBeforeAnythingIsWritten() throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(Path.of("/proc/self")), "no /proc");
        Path s = scenario();
        String[] before = listing();
        assertThat(run("export", s.toString(), "--svg", dir.resolve("p.svg").toString(), "--obj", "/proc/g.obj")).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString()).isEqualTo("/proc/g.obj: cannot write (no new file can be made in /proc)\n");
        assertThat(listing()).containsExactly(before);
    }

    @Test
    void refusesInputsThatAreNotScenarios() throws IOException {
        Path s = scenario();
        assertThat(run("export", dir.resolve("missing.json").toString(), "--glb", dir.resolve("a.glb").toString())).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString().strip()).isEqualTo(dir.resolve("missing.json") + ": no such file");
        err.getBuffer().setLength(0);
        assertThat(run("export", dir.resolve("panel.svg").toString(), "--glb", dir.resolve("a.glb").toString())).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString()).hasLineCount(1).contains("panel.svg").contains("not a project (.kitsuke) or a scenario");
        err.getBuffer().setLength(0);
        Path damaged = Files.writeString(dir.resolve("d.kitsuke"), "{\"format\": \"kitsuke\", \"version\": 1, \"bo");
        assertThat(run("export", damaged.toString(), "--glb", dir.resolve("a.glb").toString())).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString().strip()).isEqualTo(damaged + ": line 1, column 40: the JSON ends inside a string that is not closed");
        assertThat(Files.exists(dir.resolve("a.glb"))).isFalse();
        assertThat(s).exists();
    }
}
