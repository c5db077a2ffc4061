package dev.kitsuke.scenario;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.wrap.GrowthMode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class ScenarioReaderTest {
    @TempDir
    Path dir;

    private Path write(String json) throws IOException {
        Path f = dir.resolve("s.json");
        Files.writeString(f, json);
        return f;
    }

    @Test
    void fillsDefaultsAndResolvesPathsAgainstTheScenarioFolder() throws IOException {
        Scenario s = ScenarioReader.read(write("""
                { "body": "b/body.obj", "pattern": "shirt.svg",
                  "strokes": [ { "piece": "front", "pattern": [[0,0],[0,100]], "body": [[0,1.4,0.1],[0,1.0,0.1]] },
                               { "piece": 2, "pattern": [[1,2],[3,4],[5,6]], "body": [[0,1,0],[0,1,1]] } ] }
                """));
        assertThat(s.body()).isEqualTo(dir.resolve("b/body.obj"));
        assertThat(s.pattern()).isEqualTo(dir.resolve("shirt.svg"));
        assertThat(s.bodyUnits()).isEqualTo("auto");
        assertThat(s.bones()).isNull();
        assertThat(s.unfoldOnFold()).isTrue();
        assertThat(s.edgeLength()).isEqualTo(0.01);
        assertThat(s.relaxIterations()).isEqualTo(200);
        assertThat(s.growth()).isEqualTo(GrowthMode.ALONG_BODY);
        assertThat(s.refine()).isFalse();
        assertThat(s.strokes()).hasSize(2);
        assertThat(s.strokes().get(0).piece()).isEqualTo("front");
        assertThat(s.strokes().get(1).piece()).isEqualTo("2");
        assertThat(s.strokes().get(1).pattern()).containsExactly(1, 2, 3, 4, 5, 6);
        assertThat(s.strokes().get(0).body()).containsExactly(0, 1.4, 0.1, 0, 1.0, 0.1);
    }

    @Test
    void readsTheGrowthAndRefinement() throws IOException {
        Scenario s = ScenarioReader.read(write("{ \"body\": \"b.obj\", \"pattern\": \"p.svg\", \"growth\": \"from-cloth\", \"refine\": true }"));
        assertThat(s.growth()).isEqualTo(GrowthMode.FROM_CLOTH);
        assertThat(s.refine()).isTrue();
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "{ 'pattern': 'p.svg' }                                   | body: missing",
        "{ 'body': 'b.obj', 'pattern': 'p.svg', 'bodyUnits': 'ft' } | bodyUnits: 'ft' is not one of",
        "{ 'body': 'b.obj', 'pattern': 'p.svg', 'edgeLength': 0 }   | edgeLength: 0.0 m is outside",
        "{ 'body': 'b.obj', 'pattern': 'p.svg', 'colour': 1 }       | colour: unknown field",
        "{ 'body': 'b.obj', 'pattern': 'p.svg', 'version': 2 }      | version: unsupported version 2",
        "{ 'body': 'b.obj', 'pattern': 'p.svg', 'growth': 'up' }    | growth: 'up' is not one of along-body, from-cloth",
        "{ 'body': 'b.obj', 'pattern': 'p.svg', 'refine': 'yes' }   | refine: must be true or false",
        "{ 'body': 'b.obj', 'pattern': 'p.svg', 'strokes': [ { 'piece': 'a', 'pattern': [[0,0],[1,1]], 'body': [[0,0,0],[1,1]] } ] } | strokes[0].body[1]: needs 3 numbers",
        "{ 'body': 'b.obj', 'pattern': 'p.svg', 'strokes': [ { 'pattern': [[0,0],[1,1]], 'body': [[0,0,0],[1,1,1]] } ] } | strokes[0].piece: needs a piece name",
        "{ 'body': 'b.obj', 'pattern': 'p.svg', 'strokes': [ { 'piece': 0, 'pattern': [[0,0]], 'body': [[0,0,0],[1,1,1]] } ] } | strokes[0].pattern: needs at least 2 points",
        "{ 'body': 'b.obj', 'pattern': 'p.svg', 'strokes': [ { 'piece': 0, 'pattern': [[0,'x'],[1,1]], 'body': [[0,0,0],[1,1,1]] } ] } | strokes[0].pattern[0][1]: 'x' is not a number",
    })
    void badFieldsNameTheFileAndTheField(String json, String expected) throws IOException {
        Path f = write(json.replace('\'', '"'));
        assertThatThrownBy(() -> ScenarioReader.read(f))
                .isInstanceOf(BadInputException.class)
                .hasMessageStartingWith(f + ": ")
                .hasMessageContaining(expected)
                .message().doesNotContain("\n");
    }

    @Test
    void brokenJsonNamesLineAndColumn() throws IOException {
        Path f = write("{\n  \"body\": \"b.obj\",\n  \"pattern\": }\n");
        assertThatThrownBy(() -> ScenarioReader.read(f))
                .isInstanceOf(BadInputException.class)
                .hasMessageStartingWith(f + ": line 3, column 14: not valid JSON: unexpected character ('}')")
                .message().doesNotContain("Source").doesNotContain("\n");
    }

    @Test
    void anEmptyFileIsSaidToBeEmpty() throws IOException {
        Path f = write(" \n");
        assertThatThrownBy(() -> ScenarioReader.read(f)).isInstanceOf(BadInputException.class)
                .hasMessage(f + ": the file is empty (a scenario is a JSON object)");
    }

    @Test
    void anArrayAtTheTopIsSaidToBeOne() throws IOException {
        Path f = write("[{\"body\": \"b.obj\"}]");
        assertThatThrownBy(() -> ScenarioReader.read(f)).isInstanceOf(BadInputException.class)
                .hasMessage(f + ": the top level is an array, not a JSON object");
    }

    @Test
    void missingFileIsReportedByName() {
        Path f = dir.resolve("nope.json");
        assertThatThrownBy(() -> ScenarioReader.read(f)).isInstanceOf(BadInputException.class).hasMessage(f + ": no such file");
    }
}
