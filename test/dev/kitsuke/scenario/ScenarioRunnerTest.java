package dev.kitsuke.scenario;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** The wrap's names for strokes become the scenario file's. */
class ScenarioRunnerTest {
    @Test
    void strokesAreNamedAsTheFileCountsThem() {
        assertThat(ScenarioRunner.inFileTerms("stroke 1")).isEqualTo("strokes[0]");
        assertThat(ScenarioRunner.inFileTerms("stroke 12")).isEqualTo("strokes[11]");
        assertThat(ScenarioRunner.inFileTerms("body stroke 3")).isEqualTo("strokes[2].body");
        assertThat(ScenarioRunner.inFileTerms("strokes")).isEqualTo("strokes");
        assertThat(ScenarioRunner.inFileTerms("piece 'front'")).isEqualTo("piece 'front'");
    }
}
