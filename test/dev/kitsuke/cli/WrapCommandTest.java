package dev.kitsuke.cli;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.mesh.ObjFile;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.mesh.ObjWriter;
import dev.kitsuke.mesh.TriMesh;
import java.awt.image.BufferedImage;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * {@code kitsuke wrap}, run in-process: a small wrap (one rectangular piece down the default body's
 * front) in metres and in centimetres with pictures, and every kind of bad input refused with status 2,
 * one line, and the output folder untouched.
 */
class WrapCommandTest {
    private static final Path BODY = Path.of(System.getProperty("user.dir")).resolve("models/makehuman-default-apose.obj");
    private static final String FRONT = "[[0, 1.30, 0.08], [0, 1.16, 0.124], [0, 1.00, 0.116], [0, 0.92, 0.117]]";

    @TempDir
    Path dir;
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        return Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
    }

    /** A 40 x 60 cm piece in millimetres (the frame's origin at its centre: file (200, 300)). */
    private Path pattern() throws IOException {
        return Files.writeString(dir.resolve("panel.svg"), "<svg xmlns='http://www.w3.org/2000/svg' width='400mm' height='600mm' "
                + "viewBox='0 0 400 600'><path id='panel' d='M 0 0 L 400 0 L 400 600 L 0 600 Z'/></svg>");
    }

    private Path scenario(String body, String units, String piece, String patternStroke, String bodyStroke) throws IOException {
        return Files.writeString(dir.resolve("s.json"), ("{ 'body': '" + body + "', 'bodyUnits': '" + units + "', 'pattern': '" + pattern()
                + "', 'edgeLength': 0.025, 'relaxIterations': 30, 'strokes': [ { 'piece': " + piece + ", 'pattern': " + patternStroke
                + ", 'body': " + bodyStroke + " } ] }").replace('\'', '"'));
    }

    private String[] listing(Path p) throws IOException {
        try (Stream<Path> s = Files.list(p)) {
            return s.map(f -> f.getFileName().toString()).sorted().toArray(String[]::new);
        }
    }

    @Test
    void wrapsInCentimetresAndWritesTheGarmentInTheBodyFilesUnitsWithPictures() throws IOException {
        ObjFile m = ObjReader.read(BODY);
        Path cm = dir.resolve("body-cm.obj");
        ObjWriter.write(m.mesh().scaled(100), cm, new String[0], null);
        String front = FRONT.replace("1.30", "130").replace("1.16", "116").replace("1.00", "100").replace("0.92", "92")
                .replace("0.08", "8").replace("0.124", "12.4").replace("0.116", "11.6").replace("0.117", "11.7");
        Path s = scenario(cm.toString(), "auto", "'panel'", "[[200, 100], [200, 500]]", front);
        Path outDir = dir.resolve("out");
        int status = run("wrap", s.toString(), "--out", outDir.toString(), "--png", "--width", "160", "--height", "200");
        Assumptions.assumeTrue(status != RenderCommand.EXIT_NO_GL, "no OpenGL");
        assertThat(status).as(err.toString()).isZero();
        assertThat(err.toString()).contains("read as cm");
        assertThat(listing(outDir)).containsExactly("back.png", "front.png", "garment.obj", "metrics.json");
        assertThat(listing(dir)).containsExactly("body-cm.obj", "out", "panel.svg", "s.json");
        TriMesh g = ObjReader.read(outDir.resolve("garment.obj")).mesh();
        float[] b = g.bounds(new float[6]);
        // in centimetres: the panel hangs on the chest, about 60 cm tall, at z 0..30
        assertThat(b[4] - b[1]).isBetween(40f, 75f);
        assertThat(b[1]).isBetween(60f, 120f);
        String text = Files.readString(outDir.resolve("metrics.json"));
        assertThat(text).contains("\"bodyUnits\" : \"cm\"").contains("\"bones\" : \"fitted\"");
        // rest coordinates in metres: the panel's corners at (+-0.2, +-0.3)
        double maxU = Files.readAllLines(outDir.resolve("garment.obj")).stream().filter(l -> l.startsWith("vt "))
                .mapToDouble(l -> Math.abs(Double.parseDouble(l.split(" ")[1]))).max().orElse(0);
        assertThat(maxU).isCloseTo(0.2, org.assertj.core.data.Offset.offset(1e-4));
        BufferedImage img = ImageIO.read(outDir.resolve("front.png").toFile());
        assertThat(img.getWidth()).isEqualTo(160);
        assertThat(img.getHeight()).isEqualTo(200);
    }

    @Test
    void stepsAfterTheWrapPinDragAndRelaxAndEachGetsAnEntryInTheMetrics() throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        String withSteps = Files.readString(s).replaceFirst("\\}\\s*$", ", \"steps\": [ {\"pin\": [[0, 1.30, 0.09]]},"
                + " {\"drag\": {\"from\": [0, 1.0, 0.13], \"to\": [0, 0.97, 0.13], \"mode\": \"surface\", \"moves\": 3}},"
                + " {\"relax\": 5} ] }");
        Files.writeString(s, withSteps);
        Path outDir = dir.resolve("out");
        assertThat(run("wrap", s.toString(), "--out", outDir.toString())).as(err.toString()).isZero();
        JsonNode steps = new ObjectMapper().readTree(outDir.resolve("metrics.json").toFile()).get("steps");
        assertThat(steps).hasSize(3);
        assertThat(steps.get(0).get("kind").asText()).isEqualTo("pin");
        assertThat(steps.get(1).get("kind").asText()).isEqualTo("drag");
        assertThat(steps.get(1).get("maxDisplacement").asDouble()).isPositive();
        assertThat(steps.get(1).get("pinnedMoved").asDouble()).isZero();
        assertThat(steps.get(2).get("quality").get("nanVertices").asInt()).isZero();
    }

    @Test
    void theSummaryAndTheTopFiguresAreTheGarmentsAfterTheStepsAndTheWrapsOwnAreKept() throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        Files.writeString(s, Files.readString(s).replaceFirst("\\}\\s*$",
                ", \"steps\": [ {\"drag\": {\"from\": [0, 1.0, 0.13], \"to\": [0, 1.3, 0.13], \"mode\": \"vertex\", \"moves\": 2}} ] }"));
        Path outDir = dir.resolve("out");
        assertThat(run("wrap", s.toString(), "--out", outDir.toString())).as(err.toString()).isZero();
        JsonNode m = new ObjectMapper().readTree(outDir.resolve("metrics.json").toFile());
        JsonNode last = m.get("steps").get(0).get("quality");
        JsonNode wrap = m.get("wrapQuality");
        // a vertex dragged 30 cm alone stretches its edges far past the wrap's strain
        assertThat(last.get("edgeStrainMax").asDouble()).isGreaterThan(wrap.get("edgeStrainMax").asDouble() + 0.1);
        assertThat(m.get("maxStrain").asDouble()).isEqualTo(last.get("edgeStrainMax").asDouble());
        assertThat(m.get("crossingEdges").asInt()).isEqualTo(last.get("crossingEdges").asInt());
        assertThat(m.get("meetsQualityBars").asBoolean()).isFalse();
        assertThat(out.toString()).contains("after 1 step;")
                .contains(String.format(java.util.Locale.ROOT, "strain max %.2f %%", 100 * last.get("edgeStrainMax").asDouble()))
                .contains("(quality bars not met)");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "{\"drag\": {\"from\": [0, 0.95, 0.13], \"to\": [0, 5, 0.13]}}|steps[0].drag.to: is 3.",
        "{\"pin\": [[0, 1.1, 0.13]]}, {\"drag\": {\"from\": [0, 1.1, 0.13], \"to\": [0, 1.0, 0.13]}}|steps[1].drag.from: the cloth vertex there is pinned"})
    void aDragFarFromTheBodyOrFromAPinIsRefusedAndNothingIsWritten(String steps, String message) throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        Files.writeString(s, Files.readString(s).replaceFirst("\\}\\s*$", ", \"steps\": [ " + steps + " ] }"));
        Path outDir = dir.resolve("out");
        assertThat(run("wrap", s.toString(), "--out", outDir.toString())).isEqualTo(2);
        assertThat(err.toString().strip()).startsWith(s + ": " + message).doesNotContain("\n");
        assertThat(out.toString()).isEmpty();
        assertThat(outDir).doesNotExist();
    }

    /** A stroke down the panel as it hangs on the chest, paired with one 5 cm lower on the body. */
    private static final String REWRAP = "{\"wrap\": {\"strokes\": [{\"cloth\": [[0, 1.25, 0.13], [0, 1.0, 0.135]], "
            + "\"body\": [[0, 1.20, 0.11], [0, 0.95, 0.117]]}], \"relaxIterations\": 20}}";

    @Test
    void aWrapStepWrapsAgainWithStrokesOnTheClothAndGetsAnEntryInTheMetrics() throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        Files.writeString(s, Files.readString(s).replaceFirst("\\}\\s*$", ", \"steps\": [ " + REWRAP + ", {\"relax\": 3} ] }"));
        Path outDir = dir.resolve("out");
        assertThat(run("wrap", s.toString(), "--out", outDir.toString())).as(err.toString()).isZero();
        JsonNode m = new ObjectMapper().readTree(outDir.resolve("metrics.json").toFile());
        JsonNode steps = m.get("steps");
        assertThat(steps).hasSize(2);
        assertThat(steps.get(0).get("kind").asText()).isEqualTo("wrap");
        // the panel moves down with its new body stroke
        assertThat(steps.get(0).get("meanDisplacement").asDouble()).isBetween(0.02, 0.1);
        assertThat(steps.get(0).get("quality").get("nanVertices").asInt()).isZero();
        assertThat(m.get("clothVertices").asInt()).isEqualTo(steps.get(1).get("quality").get("vertices").asInt());
        assertThat(out.toString()).contains("after 2 steps;");
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "[[0, 1.25, 0.13], [0, 1.0, 0.5]]|[[0, 1.20, 0.11], [0, 0.95, 0.117]]|steps[0].wrap.strokes[0].cloth[1]: is ",
        "[[0, 1.25, 0.13], [0, 1.0, 0.135]]|[[0, 1.20, 0.11], [0, 0.95, 0.9]]|steps[0].wrap.strokes[0].body[1]: is ",
        "[[0, 1.25, 0.13]]|[[0, 1.20, 0.11], [0, 0.95, 0.117]]|steps[0].wrap.strokes[0].cloth: needs at least 2 points, has 1"})
    void aWrapStepsStrokeOffTheClothOrBodyOrTooShortIsRefusedAndNothingIsWritten(String cloth, String onBody, String message)
            throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        Files.writeString(s, Files.readString(s).replaceFirst("\\}\\s*$", ", \"steps\": [ {\"wrap\": {\"strokes\": [{\"cloth\": "
                + cloth + ", \"body\": " + onBody + "}]}} ] }"));
        Path outDir = dir.resolve("out");
        assertThat(run("wrap", s.toString(), "--out", outDir.toString())).isEqualTo(2);
        assertThat(err.toString().strip()).startsWith(s + ": " + message).doesNotContain("\n");
        assertThat(out.toString()).isEmpty();
        assertThat(outDir).doesNotExist();
    }

    @Test
    void aStepPointFarFromTheClothIsRefusedAndNothingIsWritten() throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        Files.writeString(s, Files.readString(s).replaceFirst("\\}\\s*$", ", \"steps\": [ {\"relax\": 2}, {\"pin\": [[0, 1.0, 0.13], [2, 2, 2]]} ] }"));
        Path outDir = dir.resolve("out");
        assertThat(run("wrap", s.toString(), "--out", outDir.toString())).isEqualTo(2);
        assertThat(err.toString().strip()).startsWith(s + ": steps[1].pin[1]: no cloth vertex within 5 cm").doesNotContain("\n");
        assertThat(outDir).doesNotExist();
    }

    @Test
    void aRunWithoutPicturesRemovesPicturesOfAnEarlierRun() throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        Path outDir = Files.createDirectories(dir.resolve("out"));
        Files.writeString(outDir.resolve("front.png"), "old");
        Files.writeString(outDir.resolve("notes.txt"), "mine");
        assertThat(run("wrap", s.toString(), "--out", outDir.toString())).as(err.toString()).isZero();
        assertThat(listing(outDir)).containsExactly("garment.obj", "metrics.json", "notes.txt");
    }

    @Test
    void theSameScenarioGivesTheSameGarmentBitForBit() throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        assertThat(run("wrap", s.toString(), "--out", dir.resolve("a").toString())).as(err.toString()).isZero();
        assertThat(run("wrap", s.toString(), "--out", dir.resolve("b").toString())).as(err.toString()).isZero();
        assertThat(Files.readAllBytes(dir.resolve("b/garment.obj"))).isEqualTo(Files.readAllBytes(dir.resolve("a/garment.obj")));
        assertThat(out.toString()).contains("triangles in");
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', quoteCharacter = '"', value = {
        "missing body      | MISSING | 'panel' | [[200, 100], [200, 500]] | " + FRONT + " | missing.obj: no such file",
        "malformed OBJ     | BAD     | 'panel' | [[200, 100], [200, 500]] | " + FRONT + " | coordinate is nan",
        "unknown piece     | BODY    | 'sleeve' | [[200, 100], [200, 500]] | " + FRONT + " | strokes[0].piece: no piece named 'sleeve' (pieces: 0 'panel')",
        "index out of range | BODY   | 3       | [[200, 100], [200, 500]] | " + FRONT + " | piece index 3 is out of range",
        "off the piece     | BODY    | 0       | [[200, 100], [200, 700]] | " + FRONT + " | strokes[0].pattern[1]: lies 10.0 cm outside piece 'panel'",
        "off the body      | BODY    | 'panel' | [[200, 100], [200, 500]] | [[0, 1.30, 0.08], [0, 0.92, 0.4]] | strokes[0].body[1]: is ",
        "no body stroke    | BODY    | 'panel' | [[200, 100], [200, 500]] | 'none' | strokes[0].body: needs an array of points",
        "lengths differ    | BODY    | 'panel' | [[200, 290], [200, 310]] | " + FRONT + " | differ",
    })
    void badInputExitsWith2OneLineAndNoOutput(String what, String body, String piece, String patternStroke, String bodyStroke,
                                              String expected) throws IOException {
        Path bodyFile = switch (body.strip()) {
            case "MISSING" -> dir.resolve("missing.obj");
            case "BAD" -> Files.writeString(dir.resolve("bad.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n");
            default -> BODY;
        };
        Path s = scenario(bodyFile.toString(), "auto", piece, patternStroke, bodyStroke.strip().equals("'none'") ? "'none'" : bodyStroke);
        Path fresh = dir.resolve("fresh");
        assertThat(run("wrap", s.toString(), "--out", fresh.toString())).isEqualTo(2);
        assertThat(err.toString().strip()).contains(expected).doesNotContain("\n").doesNotContain("Exception");
        assertThat(fresh).doesNotExist();
        // an existing folder is left exactly as it was
        Path old = Files.createDirectory(dir.resolve("old"));
        Files.writeString(old.resolve("metrics.json"), "old");
        assertThat(run("wrap", s.toString(), "--out", old.toString())).isEqualTo(2);
        assertThat(listing(old)).containsExactly("metrics.json");
        assertThat(Files.readString(old.resolve("metrics.json"))).isEqualTo("old");
        try (Stream<Path> files = Files.list(dir)) {
            assertThat(files.filter(f -> f.getFileName().toString().startsWith(".")).toList()).as("no staging left").isEmpty();
        }
    }

    /** A file the scenario names that is not there: the message says which scenario and which of its fields. */
    @Test
    void aMissingFileIsNamedWithTheScenarioAndItsField() throws IOException {
        Path missing = dir.resolve("gone.obj");
        Path s = scenario(missing.toString(), "auto", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        assertThat(run("wrap", s.toString(), "--out", dir.resolve("o").toString())).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo(s + ": body: " + missing + ": no such file");
    }

    @Test
    void noOpenGlForPicturesExitsWith3AndWritesNothing() throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        Path o = dir.resolve("o");
        String before = System.getProperty("kitsuke.gl");
        System.setProperty("kitsuke.gl", "none");
        try {
            assertThat(run("wrap", s.toString(), "--out", o.toString(), "--png")).isEqualTo(RenderCommand.EXIT_NO_GL);
        } finally {
            if (before == null) System.clearProperty("kitsuke.gl");
            else System.setProperty("kitsuke.gl", before);
        }
        assertThat(err.toString().strip()).startsWith("kitsuke wrap: no OpenGL for --png: ").doesNotContain("\n");
        assertThat(o).doesNotExist();
    }

    @Test
    void bodyPointsInMetresOnABodyInCentimetresAreNamedByIndexWithTheUnitsHint() throws IOException {
        Path cm = dir.resolve("body-cm.obj");
        ObjWriter.write(ObjReader.read(BODY).mesh().scaled(100), cm, new String[0], null);
        Path s = scenario(cm.toString(), "auto", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        assertThat(run("wrap", s.toString(), "--out", dir.resolve("o").toString())).isEqualTo(2);
        assertThat(err.toString().strip()).startsWith(s + ": strokes[0].body[0]: is ")
                .endsWith("cm from the body surface (at most 5 cm); body points are in the body file's units (cm), and read in m this one would lie on the body")
                .doesNotContain("\n");
        assertThat(dir.resolve("o")).doesNotExist();
    }

    @ParameterizedTest
    @CsvSource({"mm, 0.00163", "cm, 0.0163"})
    void aBodyNoPersonsSizeInTheUnitsGivenIsNamedBeforeTheStrokes(String units, String metres) throws IOException {
        Path s = scenario(BODY.toString(), units, "'panel'", "[[200, 100], [200, 500]]", FRONT);
        assertThat(run("wrap", s.toString(), "--out", dir.resolve("o").toString())).isEqualTo(2);
        assertThat(err.toString()).isEqualTo(s + ": bodyUnits: the body is " + metres + " m tall read in " + units
                + ": no person is under 0.3 m or over 3.0 m (is " + BODY + " in other units?)\n");
        assertThat(dir.resolve("o")).doesNotExist();
    }

    @Test
    void unpinningWhenNothingIsPinnedSaysSo() throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        String text = Files.readString(s).strip();
        Files.writeString(s, text.substring(0, text.length() - 1) + ", \"steps\": [{\"unpin\": [[0, 1.1, 0.12]]}] }");
        assertThat(run("wrap", s.toString(), "--out", dir.resolve("o").toString())).isEqualTo(2);
        assertThat(err.toString()).isEqualTo(s + ": steps[0].unpin[0]: there are no pins to unpin\n");
        assertThat(dir.resolve("o")).doesNotExist();
        // with a pin, an unpin far from it still names the distance to it
        Files.writeString(s, text.substring(0, text.length() - 1) + ", \"steps\": [{\"pin\": [[0, 1.1, 0.12]]}, {\"unpin\": [[0, 1.3, 0.1]]}] }");
        err.getBuffer().setLength(0);
        assertThat(run("wrap", s.toString(), "--out", dir.resolve("o").toString())).isEqualTo(2);
        assertThat(err.toString()).startsWith(s + ": steps[1].unpin[0]: no pin within 5 cm of the point (nearest ").endsWith(" cm)\n");
    }

    @Test
    void anOutWhereNoFolderCanBeMadeIsRefusedBeforeTheWrap() throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(Path.of("/proc/self")), "no /proc");
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        assertThat(run("wrap", s.toString(), "--out", "/proc/kitsuke-out")).isEqualTo(2);
        assertThat(err.toString()).isEqualTo("/proc/kitsuke-out: cannot write (no new file can be made in /proc)\n");
        assertThat(out.toString()).isEmpty();
    }

    @Test
    void aTruncatedOrMissingScenarioIsNamedPlainly() throws IOException {
        Path s = Files.writeString(dir.resolve("trunc.json"), "{\"body\": \"" + BODY + "\", \"strokes\": [ {\"piece\": 0,\n");
        Path o = dir.resolve("o");
        assertThat(run("wrap", s.toString(), "--out", o.toString())).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo(s + ": line 1, column " + (BODY.toString().length() + 27)
                + ": the JSON ends before the object that starts there is closed");
        err.getBuffer().setLength(0);
        assertThat(run("wrap", dir.resolve("nope.json").toString(), "--out", o.toString())).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo(dir.resolve("nope.json") + ": no such file");
        assertThat(o).doesNotExist();
    }

    @Test
    void aMissingProjectAndOtherPatternKindsAreRefusedClearly() throws IOException {
        Path s = Files.writeString(dir.resolve("s.json"), "{ \"body\": \"" + BODY + "\", \"pattern\": \"shirt.kitsuke\" }");
        assertThat(run("wrap", s.toString(), "--out", dir.resolve("o").toString())).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo(s + ": pattern: " + dir.resolve("shirt.kitsuke") + ": no such file");
        Path t = Files.writeString(dir.resolve("t.json"), "{ \"body\": \"" + BODY + "\", \"pattern\": \"shirt.dxf\" }");
        err.getBuffer().setLength(0);
        assertThat(run("wrap", t.toString(), "--out", dir.resolve("o").toString())).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo(t + ": pattern: 'shirt.dxf' is not an .svg, a GarmentCode *_specification.json or a project (.kitsuke)");
        assertThat(dir.resolve("o")).doesNotExist();
    }

    @Test
    void anOutputPathThatIsAFileIsRefusedBeforeTheWrap() throws IOException {
        Path s = scenario(BODY.toString(), "m", "'panel'", "[[200, 100], [200, 500]]", FRONT);
        Path file = Files.writeString(dir.resolve("taken"), "x");
        assertThat(run("wrap", s.toString(), "--out", file.toString())).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo(file + ": is a file, not a folder");
        assertThat(Files.readString(file)).isEqualTo("x");
    }
}
