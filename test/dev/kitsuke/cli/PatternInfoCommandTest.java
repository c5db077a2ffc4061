package dev.kitsuke.cli;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code kitsuke pattern-info}, run in-process as the command line would. */
class PatternInfoCommandTest {
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        return Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
    }

    @Test
    void svgPieceAreasPerimetersAndMeshStats(@TempDir Path dir) throws Exception {
        Path svg = dir.resolve("two.svg");
        Files.writeString(svg, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"1000mm\" height=\"1000mm\" viewBox=\"0 0 1000 1000\">"
                + "<path id=\"a\" d=\"M0 0 H200 V100 H0 z\"/><path id=\"b\" d=\"M300 0 H400 V100 H300 z\"/></svg>");
        assertThat(run("pattern-info", svg.toString(), "--edge-length", "0.02")).isEqualTo(0);
        JsonNode j = new ObjectMapper().readTree(out.toString());
        assertThat(j.path("edgeLength").asDouble()).isEqualTo(0.02);
        assertThat(j.path("pieces")).hasSize(2);
        JsonNode a = j.path("pieces").get(0);
        assertThat(a.path("name").asText()).isEqualTo("a");
        assertThat(a.path("area").asDouble()).isCloseTo(0.02, within(1e-12));
        assertThat(a.path("perimeter").asDouble()).isCloseTo(0.6, within(1e-12));
        assertThat(a.path("mesh").path("triangles").asInt()).isGreaterThan(50);
        assertThat(a.path("mesh").path("minAngleDegrees").asDouble()).isGreaterThanOrEqualTo(20);
        assertThat(j.path("seamCount").asInt()).isZero();
        assertThat(err.toString()).isEmpty();
    }

    @Test
    void anExportedSvgReadsBackWithItsStrokesPieceAndOrder(@TempDir Path dir) throws Exception {
        dev.kitsuke.pattern.Pattern p = dev.kitsuke.pattern.DefaultScene.create().pattern();
        Path svg = dir.resolve("scene.svg");
        dev.kitsuke.pattern.io.SvgPatternWriter.write(p, svg);
        assertThat(p.strokes()).isNotEmpty();
        assertThat(run("pattern-info", svg.toString(), "--edge-length", "0.05")).as(err.toString()).isEqualTo(0);
        JsonNode j = new ObjectMapper().readTree(out.toString());
        assertThat(j.path("strokeCount").asInt()).isEqualTo(p.strokes().size());
        for (int k = 0; k < p.strokes().size(); k++) {
            dev.kitsuke.pattern.Stroke2D st = p.strokes().get(k);
            JsonNode n = j.path("strokes").get(k);
            assertThat(n.path("piece").asText()).isEqualTo(p.pieces().get(st.piece()).name());
            assertThat(n.path("order").asInt()).isEqualTo(st.order());
            assertThat(n.path("points").asInt()).isEqualTo(st.pointCount());
        }
    }

    @Test
    void aProjectsStrokesComeWithTheirPointsWhereTheEditorShowsThem(@TempDir Path dir) throws Exception {
        dev.kitsuke.pattern.Pattern p = dev.kitsuke.pattern.DefaultScene.create().pattern();
        Path project = dir.resolve("scene.kitsuke");
        dev.kitsuke.project.ProjectWriter.write(new dev.kitsuke.project.Project(dev.kitsuke.project.BodyRef.defaultBody(), p,
                dev.kitsuke.wrap.StrokeSet.EMPTY, null, null, null, dev.kitsuke.project.Settings.defaults()), project);
        assertThat(run("pattern-info", project.toString(), "--edge-length", "0.05")).as(err.toString()).isEqualTo(0);
        JsonNode j = new ObjectMapper().readTree(out.toString());
        for (int k = 0; k < p.strokes().size(); k++) {
            dev.kitsuke.pattern.Stroke2D st = p.strokes().get(k);
            JsonNode layout = j.path("strokes").get(k).path("layout");
            // what a scenario on this project gives as the stroke's pattern points
            assertThat(layout).hasSize(st.pointCount());
            for (int i = 0; i < st.pointCount(); i++) {
                double[] q = p.pieces().get(st.piece()).toLayout(st.x(i), st.y(i), new double[2]);
                assertThat(layout.get(i).get(0).asDouble()).isCloseTo(q[0], within(1e-6));
                assertThat(layout.get(i).get(1).asDouble()).isCloseTo(q[1], within(1e-6));
            }
        }
    }

    @Test
    void theEdgeLengthRangeIsAWrapsAndTheHelpNamesProjects(@TempDir Path dir) throws Exception {
        Path svg = Files.writeString(dir.resolve("a.svg"), "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 100 100\">"
                + "<path id=\"a\" d=\"M0 0 H100 V100 H0 z\"/></svg>");
        assertThat(run("pattern-info", svg.toString(), "--edge-length", "0.0001")).isEqualTo(2);
        assertThat(err.toString()).isEqualTo("--edge-length: 0.0001 m is outside 0.002..0.2 m\n");
        assertThat(out.toString()).isEmpty();
        assertThat(run("pattern-info", svg.toString(), "--edge-length", "0.5")).isEqualTo(2);
        assertThat(run("pattern-info", "--help")).isZero();
        assertThat(out.toString()).contains(".kitsuke").contains("strokes");
    }

    @Test
    void garmentCodeShirtReportsEighteenSeamsWithBothLengths() throws Exception {
        Path shirt = Path.of(System.getProperty("user.dir")).resolve("../shared/patterns/garmentcode-shirt_specification.json");
        Assumptions.assumeTrue(Files.exists(shirt), "shared patterns absent");
        assertThat(run("pattern-info", shirt.toString())).isEqualTo(0);
        JsonNode j = new ObjectMapper().readTree(out.toString());
        assertThat(j.path("pieces")).hasSize(8);
        assertThat(j.path("seamCount").asInt()).isEqualTo(18);
        for (JsonNode s : j.path("seams")) {
            assertThat(s.path("lengthA").asDouble()).isCloseTo(s.path("lengthB").asDouble(), within(0.005 * s.path("lengthA").asDouble()));
        }
        assertThat(j.path("mesh").path("area").asDouble()).isCloseTo(j.path("mesh").path("outlineArea").asDouble(),
                within(1e-3 * j.path("mesh").path("outlineArea").asDouble()));
    }

    @Test
    void badFileOrArgumentExitsWithStatus2AndOneLine(@TempDir Path dir) throws Exception {
        Path bad = dir.resolve("bad.json");
        Files.writeString(bad, "{\"pattern\": {\"panels\": {}}}");
        assertThat(run("pattern-info", bad.toString())).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo("bad.json: pattern.panels: missing or empty");
        assertThat(out.toString()).isEmpty();
        StringWriter e2 = new StringWriter();
        int status = Main.run(new String[] {"pattern-info", bad.toString(), "--edge-length", "0"}, new PrintWriter(new StringWriter(), true), new PrintWriter(e2, true));
        assertThat(status).isEqualTo(2);
        assertThat(e2.toString().strip().lines()).hasSize(1);
        assertThat(e2.toString()).startsWith("--edge-length:");
    }

    @Test
    void truncatedOrMissingFilesAreNamedWithLineColumnAndAPlainReason(@TempDir Path dir) throws Exception {
        Path trunc = Files.writeString(dir.resolve("trunc.json"), "{\"pattern\": {\"panels\": {\n");
        assertThat(run("pattern-info", trunc.toString())).isEqualTo(2);
        assertThat(err.toString()).isEqualTo("trunc.json: line 1, column 24: the JSON ends before the object that starts there is closed\n");
        assertThat(out.toString()).isEmpty();
        err.getBuffer().setLength(0);
        assertThat(run("pattern-info", dir.resolve("nope.json").toString())).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo(dir.resolve("nope.json") + ": no such file");
        err.getBuffer().setLength(0);
        assertThat(run("pattern-info", dir.resolve("nope.svg").toString())).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo(dir.resolve("nope.svg") + ": no such file");
        err.getBuffer().setLength(0);
        assertThat(run("pattern-info", dir.toString())).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo(dir + ": is a folder, not a file");
        assertThat(out.toString()).isEmpty();
    }
}
