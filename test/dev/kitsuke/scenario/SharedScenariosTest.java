package dev.kitsuke.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import dev.kitsuke.cli.Main;
import dev.kitsuke.mesh.ObjFile;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesher;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Stroke2D;
import dev.kitsuke.pattern.io.ImportedPattern;
import dev.kitsuke.pattern.io.PatternFiles;
import dev.kitsuke.pattern.io.SvgPatternWriter;
import dev.kitsuke.project.BodyRef;
import dev.kitsuke.project.Project;
import dev.kitsuke.project.ProjectWriter;
import dev.kitsuke.project.Settings;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.WrapRequest;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The wrap scenarios of both shared bodies with both shared patterns (fixtures beside this class, with
 * {@code @shared/} standing for the {@code ../shared} folder), and the default scene, run through
 * {@code kitsuke wrap}. Each scenario actually run is also kept in {@code target/scenarios/} so it can be
 * run again from the command line.
 * <p>
 * Asserted: exit 0, both files, every metrics field, no NaN, no cloth vertex inside the body, a garment.obj
 * that matches the metrics. The other quality bars (0 crossing edges, 0 flipped triangles, strain max 10 %
 * and mean 2 %) are asserted where they hold now ({@link #HOLDING}: every bar for the default scene, for the
 * FreeSewing T-shirt's four pieces on both bodies, which its SVG leaves unsewn, and for the same T-shirt sewn
 * on both bodies); the GarmentCode shirt's do not hold yet (its ease crumples at the sides under the
 * sleeves) and are printed. The fixtures use 2 cm edges and 300 relaxation iterations, to keep the test a few seconds per scenario.
 */
class SharedScenariosTest {
    static final Path REPO = Path.of(System.getProperty("user.dir"));
    static final Path SHARED = REPO.resolve("../shared").normalize();
    static final List<String> FIELDS = List.of("wrapMillis", "clothVertices", "clothTriangles", "clothEdges", "penetratingVertices",
            "crossingEdges", "flippedTriangles", "nanCount", "maxStrain", "meanStrain", "maxAreaStrain", "meanAreaStrain",
            "boneCrossingEdges", "meetsQualityBars", "bodyUnits", "bones", "pieces", "strokes", "edgeLength", "relaxIterations", "wrapQuality",
            "steps");
    /** The quality bars beyond NaN and penetration that hold now, by scenario: these are asserted. */
    static final Set<String> HOLDING = Set.of("default-scene:crossingEdges", "default-scene:flippedTriangles", "default-scene:maxStrain",
            "default-scene:meanStrain",
            "apose-teagan:crossingEdges", "apose-teagan:flippedTriangles", "apose-teagan:maxStrain", "apose-teagan:meanStrain",
            "hm08-teagan:crossingEdges", "hm08-teagan:flippedTriangles", "hm08-teagan:maxStrain", "hm08-teagan:meanStrain",
            "apose-teagan-sewn:crossingEdges", "apose-teagan-sewn:flippedTriangles", "apose-teagan-sewn:maxStrain", "apose-teagan-sewn:meanStrain",
            "hm08-teagan-sewn:crossingEdges", "hm08-teagan-sewn:flippedTriangles", "hm08-teagan-sewn:maxStrain",
            "hm08-teagan-sewn:meanStrain");
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    @ParameterizedTest
    @ValueSource(strings = {"apose-teagan", "apose-garmentcode", "hm08-teagan", "hm08-garmentcode"})
    void sharedBodyAndPattern(String name) throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(SHARED.resolve("models")) && Files.isDirectory(SHARED.resolve("patterns")), "no ../shared");
        String json;
        try (InputStream in = SharedScenariosTest.class.getResourceAsStream(name + ".json")) {
            json = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
        Path scenario = keep(name, json.replace("@shared/", SHARED.toString().replace('\\', '/') + "/"));
        check(name, scenario);
    }

    @Test
    void defaultScene() throws IOException {
        // the default T-shirt, sewn, as a project file, wrapped as the window wraps it
        DefaultScene scene = DefaultScene.create();
        Path project = REPO.resolve("target/scenarios/default-tshirt" + Project.EXTENSION);
        Files.createDirectories(project.getParent());
        ProjectWriter.write(new Project(BodyRef.defaultBody(), scene.pattern(), StrokeSet.EMPTY, null, null, null, Settings.defaults()), project);
        ImportedPattern read = PatternFiles.readImported(project, true);
        assertThat(read.pattern()).isEqualTo(scene.pattern());
        ObjectNode root = JSON.createObjectNode();
        root.put("body", REPO.resolve(DefaultScene.BODY).toString());
        root.put("pattern", project.toString());
        root.put("edgeLength", Settings.defaults().edgeLength());
        ArrayNode strokes = root.putArray("strokes");
        double[] xy = new double[2];
        for (Stroke2D s : scene.pattern().strokes()) {
            ObjectNode st = strokes.addObject();
            st.put("piece", scene.pattern().pieces().get(s.piece()).name());
            ArrayNode pat = st.putArray("pattern");
            for (int i = 0; i < s.pointCount(); i++) {
                read.toFile(s.piece(), s.x(i), s.y(i), xy);
                pat.addArray().add(xy[0]).add(xy[1]);
            }
            ArrayNode body = st.putArray("body");
            float[] b = scene.bodyStrokes().get(s.order() - 1);
            for (int i = 0; i < b.length; i += 3) body.addArray().add(b[i]).add(b[i + 1]).add(b[i + 2]);
        }
        root.put("relaxIterations", WrapRequest.DEFAULT_RELAX_ITERATIONS);
        JsonNode m = check("default-scene", keep("default-scene", JSON.writerWithDefaultPrettyPrinter().writeValueAsString(root)));
        assertThat(m.get("clothVertices").asInt()).isEqualTo(PatternMesher.mesh(scene.pattern(), Settings.defaults().edgeLength()).vertexCount());
    }

    /**
     * The FreeSewing T-shirt sewn ({@link TeaganSeams}: its SVG carries no seams, so the other Teagan
     * scenarios dress its four pieces each on its own), as a project file made here, with the strokes of
     * the unsewn scenario on each body.
     */
    @ParameterizedTest
    @ValueSource(strings = {"apose-teagan", "hm08-teagan"})
    void sewnFreeSewingTShirt(String unsewn) throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(SHARED.resolve("models")) && Files.isDirectory(SHARED.resolve("patterns")), "no ../shared");
        ImportedPattern svg = PatternFiles.readImported(SHARED.resolve("patterns/freesewing-teagan-tshirt.svg"), true);
        Path project = REPO.resolve("target/scenarios/teagan-sewn" + Project.EXTENSION);
        Files.createDirectories(project.getParent());
        Pattern withSeams = TeaganSeams.sew(svg.pattern());
        ProjectWriter.write(new Project(BodyRef.defaultBody(), withSeams, StrokeSet.EMPTY, null, null, null, Settings.defaults()), project);
        ImportedPattern sewn = PatternFiles.readImported(project, true);
        assertThat(sewn.pattern().seams()).isEqualTo(withSeams.seams());
        for (var seam : withSeams.seams()) assertThat(seam.lengthsDiffer(withSeams)).as("%s", seam).isFalse();
        ObjectNode root;
        try (InputStream in = SharedScenariosTest.class.getResourceAsStream(unsewn + ".json")) {
            root = (ObjectNode) JSON.readTree(new String(in.readAllBytes(), StandardCharsets.UTF_8).replace("@shared/", SHARED.toString().replace('\\', '/') + "/"));
        }
        root.put("pattern", project.toString());
        // the strokes' pattern points from the SVG's coordinates to the project's (its layout)
        double[] xy = new double[2];
        for (JsonNode st : root.get("strokes")) {
            int piece = PieceResolver.resolve(svg, st.get("piece").asText(), "strokes.piece");
            for (JsonNode pt : st.get("pattern")) {
                svg.toPiece(piece, pt.get(0).asDouble(), pt.get(1).asDouble(), xy);
                sewn.toFile(piece, xy[0], xy[1], xy);
                ((ArrayNode) pt).set(0, xy[0]);
                ((ArrayNode) pt).set(1, xy[1]);
            }
        }
        String name = unsewn + "-sewn";
        JsonNode m = check(name, keep(name, JSON.writerWithDefaultPrettyPrinter().writeValueAsString(root)));
        // the seams are sewn: their vertices welded, one garment of fewer vertices than the four pieces apart
        double edge = root.get("edgeLength").asDouble();
        int welded = PatternMesher.mesh(withSeams, edge).vertexCount(), apart = PatternMesher.mesh(svg.pattern(), edge).vertexCount();
        assertThat(welded).isLessThan(apart - 100);
        assertThat(m.get("clothVertices").asInt()).isEqualTo(welded);
    }

    /**
     * Drags on the dressed FreeSewing T-shirt (surface drags 10 cm down and back up, one against two pins
     * on the back hem, a short vertex drag, then unpinned and relaxed): every quality bar holds after
     * every step, and pins do not move.
     */
    @Test
    void dragsOnTheDressedTShirtKeepTheQualityBars() throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(SHARED.resolve("models")) && Files.isDirectory(SHARED.resolve("patterns")), "no ../shared");
        String json;
        try (InputStream in = SharedScenariosTest.class.getResourceAsStream("apose-teagan-drags.json")) {
            json = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
        JsonNode m = check("apose-teagan-drags", keep("apose-teagan-drags", json.replace("@shared/", SHARED.toString().replace('\\', '/') + "/")));
        JsonNode steps = m.get("steps");
        assertThat(steps.size()).isEqualTo(7);
        for (JsonNode step : steps) {
            JsonNode q = step.get("quality");
            String figures = String.format(Locale.ROOT, "step %d (%s): moved mean %.2f cm, max %.2f cm; penetrating %d, crossing %d, flipped %d, NaN %d, strain max %.2f %% mean %.2f %%",
                    step.get("index").asInt(), step.get("kind").asText(), 100 * step.get("meanDisplacement").asDouble(), 100 * step.get("maxDisplacement").asDouble(),
                    q.get("penetratingVertices").asInt(), q.get("crossingEdges").asInt(), q.get("flippedTriangles").asInt(), q.get("nanVertices").asInt(),
                    100 * q.get("edgeStrainMax").asDouble(), 100 * q.get("edgeStrainMean").asDouble());
            System.out.println("[scenario] apose-teagan-drags " + figures);
            assertThat(q.get("penetratingVertices").asInt()).as(figures).isZero();
            assertThat(q.get("crossingEdges").asInt()).as(figures).isZero();
            assertThat(q.get("flippedTriangles").asInt()).as(figures).isZero();
            assertThat(q.get("nanVertices").asInt()).as(figures).isZero();
            assertThat(q.get("edgeStrainMax").asDouble()).as(figures).isLessThanOrEqualTo(0.10);
            assertThat(step.get("pinnedMoved").asDouble()).as(figures).isZero();
        }
        // the first drag carried the garment down with the grabbed point
        assertThat(steps.get(0).get("meanDisplacement").asDouble()).isGreaterThan(0.03);
    }

    /** Writes the scenario where a user can run it again. */
    private static Path keep(String name, String json) throws IOException {
        Path f = REPO.resolve("target/scenarios/" + name + ".json");
        Files.createDirectories(f.getParent());
        Files.writeString(f, json);
        return f;
    }

    /** @return the scenario's metrics */
    private JsonNode check(String name, Path scenario) throws IOException {
        Path out = dir.resolve(name);
        StringWriter o = new StringWriter(), e = new StringWriter();
        int status = Main.run(new String[] {"wrap", scenario.toString(), "--out", out.toString()}, new PrintWriter(o, true), new PrintWriter(e, true));
        assertThat(status).as(e.toString()).isZero();
        assertThat(out.resolve("garment.obj")).isRegularFile();
        assertThat(out.resolve("metrics.json")).isRegularFile();
        try (var files = Files.list(out)) {
            assertThat(files.map(f -> f.getFileName().toString()).sorted().toList()).containsExactly("garment.obj", "metrics.json");
        }
        JsonNode m = JSON.readTree(out.resolve("metrics.json").toFile());
        List<String> names = new ArrayList<>();
        for (Iterator<String> it = m.fieldNames(); it.hasNext(); ) names.add(it.next());
        assertThat(names).containsExactlyElementsOf(FIELDS);
        String figures = String.format(Locale.ROOT, "%s: %d vertices, %d triangles, %d ms; penetrating %d, crossing %d, flipped %d, NaN %d, "
                        + "strain max %.2f %% mean %.2f %%, area strain max %.2f %% mean %.2f %%, bone crossing %d, bars %s",
                name, m.get("clothVertices").asInt(), m.get("clothTriangles").asInt(), m.get("wrapMillis").asLong(),
                m.get("penetratingVertices").asInt(), m.get("crossingEdges").asInt(), m.get("flippedTriangles").asInt(), m.get("nanCount").asInt(),
                100 * m.get("maxStrain").asDouble(), 100 * m.get("meanStrain").asDouble(), 100 * m.get("maxAreaStrain").asDouble(),
                100 * m.get("meanAreaStrain").asDouble(), m.get("boneCrossingEdges").asInt(), m.get("meetsQualityBars").asBoolean() ? "met" : "NOT met");
        System.out.println("[scenario] " + figures);
        assertThat(m.get("nanCount").asInt()).as(figures).isZero();
        assertThat(m.get("penetratingVertices").asInt()).as(figures).isZero();
        if (HOLDING.contains(name + ":crossingEdges")) assertThat(m.get("crossingEdges").asInt()).as(figures).isZero();
        if (HOLDING.contains(name + ":flippedTriangles")) assertThat(m.get("flippedTriangles").asInt()).as(figures).isZero();
        if (HOLDING.contains(name + ":maxStrain")) assertThat(m.get("maxStrain").asDouble()).as(figures).isLessThanOrEqualTo(0.10);
        if (HOLDING.contains(name + ":meanStrain")) assertThat(m.get("meanStrain").asDouble()).as(figures).isLessThanOrEqualTo(0.02);
        // the garment file agrees with the metrics, in the body file's units (metres here)
        ObjFile g = ObjReader.read(out.resolve("garment.obj"));
        assertThat(g.mesh().vertexCount()).isEqualTo(m.get("clothVertices").asInt());
        assertThat(g.mesh().triangleCount()).isEqualTo(m.get("clothTriangles").asInt());
        float[] b = g.mesh().bounds(new float[6]);
        assertThat(b[4] - b[1]).as("garment height, m").isBetween(0.2f, 1.0f);
        long vt = Files.readAllLines(out.resolve("garment.obj")).stream().filter(l -> l.startsWith("vt ")).count();
        assertThat(vt).as("a vt per vertex, more on seams").isGreaterThanOrEqualTo(m.get("clothVertices").asInt());
        return m;
    }
}
