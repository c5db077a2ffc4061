package dev.kitsuke.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The wrap's names for strokes become the scenario file's; what loading a scenario says. */
class ScenarioRunnerTest {
    private static final Path BODY = Path.of(System.getProperty("user.dir")).resolve("models/makehuman-default-apose.obj");

    /** Pieces with no seams between them (as a FreeSewing SVG has) go on apart: loading says so, and how to sew them. */
    @Test
    void piecesWithoutSeamsAreSaidToGoOnApart(@TempDir Path dir) throws IOException {
        Path svg = Files.writeString(dir.resolve("two.svg"), "<svg xmlns='http://www.w3.org/2000/svg' width='600' height='600'>"
                + "<rect id='front' x='0' y='0' width='250' height='400'/><rect id='back' x='300' y='0' width='250' height='400'/></svg>");
        Path s = Files.writeString(dir.resolve("s.json"), "{ \"body\": \"" + BODY.toString().replace('\\', '/') + "\", \"pattern\": \"two.svg\" }");
        ScenarioInputs in = ScenarioRunner.load(ScenarioReader.read(s));
        assertThat(in.warnings()).anyMatch(w -> w.equals(svg + ": 2 pieces and no seams, so each piece is dressed on its own;"
                + " sew them in the window (W) and save a project to dress them as one garment"));
    }

    @Test
    void strokesAreNamedAsTheFileCountsThem() {
        assertThat(ScenarioRunner.inFileTerms("stroke 1")).isEqualTo("strokes[0]");
        assertThat(ScenarioRunner.inFileTerms("stroke 12")).isEqualTo("strokes[11]");
        assertThat(ScenarioRunner.inFileTerms("body stroke 3")).isEqualTo("strokes[2].body");
        assertThat(ScenarioRunner.inFileTerms("strokes")).isEqualTo("strokes");
        assertThat(ScenarioRunner.inFileTerms("piece 'front'")).isEqualTo("piece 'front'");
    }
}
