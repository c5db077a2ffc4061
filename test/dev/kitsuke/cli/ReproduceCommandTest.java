package dev.kitsuke.cli;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ReproduceCommandTest {
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        return Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
    }

    @Test
    void oneFigureWritesItsJsonAndTheIndexWithTheClaimBesideOurNumbers(@TempDir Path dir) throws Exception {
        Path outDir = dir.resolve("gallery");
        assertThat(run("reproduce", "--out", outDir.toString(), "--figure", "12", "--quick", "--no-pictures")).isZero();
        JsonNode fig = new ObjectMapper().readTree(outDir.resolve("fig12.json").toFile());
        assertThat(fig.get("figure").asText()).isEqualTo("fig12");
        assertThat(fig.get("metrics").get("agreement").asDouble()).isGreaterThan(0.99);
        assertThat(fig.get("asPaper").isBoolean()).isTrue();
        String index = Files.readString(outDir.resolve("index.html"));
        assertThat(index).contains("Fig. 12").contains("Skin").contains("fig12.json");
        assertThat(fig.get("judged").asBoolean()).isTrue();
        assertThat(out.toString()).contains(": 1 figure: " + (fig.get("asPaper").asBoolean() ? "1" : "0") + " as the paper says");
    }

    @Test
    void theScreenWithoutPicturesIsNotJudged(@TempDir Path dir) throws Exception {
        Path outDir = dir.resolve("gallery");
        assertThat(run("reproduce", "--out", outDir.toString(), "--figure", "1", "--quick", "--no-pictures")).isZero();
        JsonNode fig = new ObjectMapper().readTree(outDir.resolve("fig1.json").toFile());
        assertThat(fig.get("judged").asBoolean()).isFalse();
        assertThat(fig.get("asPaper").asBoolean()).isFalse();
        assertThat(out.toString()).contains("fig1   unjudged")
                .contains(": 1 figure: 0 as the paper says, 1 not judged (nothing drawn: its claim is its picture); in ");
        assertThat(Files.readString(outDir.resolve("index.html"))).contains("Not judged: nothing drawn.");
    }

    @Test
    void aFigureTheCommandDoesNotKnowIsRefusedAndNothingIsWritten(@TempDir Path dir) {
        Path outDir = dir.resolve("gallery");
        assertThat(run("reproduce", "--out", outDir.toString(), "--figure", "16")).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString()).contains("--figure").contains("1 to 15");
        assertThat(outDir).doesNotExist();
    }

    @Test
    void anOutThatIsAFileOrCannotBeMadeIsAUsersMistake(@TempDir Path dir) throws Exception {
        Path file = Files.writeString(dir.resolve("x.txt"), "a file");
        assertThat(run("reproduce", "--out", file.toString(), "--figure", "12", "--quick", "--no-pictures")).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString()).isEqualTo(file + ": is a file, not a folder\n");
        Assumptions.assumeTrue(Files.isDirectory(Path.of("/proc/self")), "no /proc");
        err.getBuffer().setLength(0);
        assertThat(run("reproduce", "--out", "/proc/kitsuke-out", "--figure", "12", "--quick", "--no-pictures")).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString()).isEqualTo("/proc/kitsuke-out: cannot write (no new folder can be made in /proc)\n");
        assertThat(out.toString()).isEmpty();
    }

    @Test
    void figureNineIsTheGrowthComparisonOfFigureEight() {
        assertThat(dev.kitsuke.reproduce.Figures.covering(9).id()).isEqualTo("fig8");
        assertThat(dev.kitsuke.reproduce.Figures.covering(15).id()).isEqualTo("fig4");
    }
}
