package dev.kitsuke.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

class MainTest {
    @Test
    void aFileAloneIsTheWindowsToOpenAndTheCommandsStillParse() {
        Main main = new Main();
        CommandLine.ParseResult r = new CommandLine(main).parseArgs("shirt.kitsuke");
        assertThat(r.hasSubcommand()).isFalse();
        assertThat(main.file).isEqualTo(Path.of("shirt.kitsuke"));
        Main other = new Main();
        CommandLine.ParseResult sub = new CommandLine(other).parseArgs("pattern-info", "shirt.svg");
        assertThat(sub.subcommand().commandSpec().name()).isEqualTo("pattern-info");
        assertThat(other.file).isNull();
    }

    @Test
    void aNameThatIsNoFileIsOneLineAndNoWindow() {
        StringWriter err = new StringWriter();
        int status = Main.run(new String[] {"rendr"}, new PrintWriter(new StringWriter()), new PrintWriter(err, true));
        assertThat(status).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString().trim()).isEqualTo("rendr: no such file, nor a command (see 'kitsuke --help')");
    }

    @Test
    void twoFilesAreOneLineNamingTheHelp() {
        StringWriter err = new StringWriter();
        int status = Main.run(new String[] {"a.kitsuke", "b.kitsuke"}, new PrintWriter(new StringWriter()), new PrintWriter(err, true));
        assertThat(status).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString().trim()).isEqualTo("Unmatched argument at index 1: 'b.kitsuke' (see 'kitsuke --help')");
    }

    @Test
    void aCommandStoppedFromOutsideSaysSoAndWritesNothing(@TempDir Path dir) throws Exception {
        // a wrap that takes minutes: a 40 x 60 cm panel at 1 cm, a hundred thousand relaxation iterations
        Path panel = Files.writeString(dir.resolve("panel.svg"), "<svg xmlns='http://www.w3.org/2000/svg' width='400mm' height='600mm' "
                + "viewBox='0 0 400 600'><path id='panel' d='M 0 0 L 400 0 L 400 600 L 0 600 Z'/></svg>");
        Path scenario = Files.writeString(dir.resolve("long.json"), ("{ 'body': '" + Path.of("models/makehuman-default-apose.obj").toAbsolutePath()
                + "', 'pattern': '" + panel + "', 'edgeLength': 0.01, 'relaxIterations': 100000, 'strokes': [ { 'piece': 'panel',"
                + " 'pattern': [[200, 100], [200, 500]], 'body': [[0, 1.30, 0.08], [0, 1.16, 0.124], [0, 1.00, 0.116], [0, 0.92, 0.117]] } ] }")
                .replace('\'', '"'));
        Path out = dir.resolve("out");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), Main.class.getName(), "wrap", scenario.toString(),
                "--out", out.toString()).redirectOutput(ProcessBuilder.Redirect.DISCARD).start();
        try {
            // two seconds of processor time: past the start, into the wrap (which prints nothing until it ends)
            long until = System.nanoTime() + TimeUnit.SECONDS.toNanos(60);
            while (p.isAlive() && System.nanoTime() < until
                    && p.toHandle().info().totalCpuDuration().map(d -> d.toMillis() < 2000).orElse(true)) {
                Thread.sleep(50);
            }
            assertThat(p.isAlive()).isTrue();
            // SIGTERM, as kill and Ctrl+C's neighbours send it (Process.destroy would also close the stream read below)
            p.toHandle().destroy();
            assertThat(p.waitFor(30, TimeUnit.SECONDS)).isTrue();
            String err = new String(p.getErrorStream().readAllBytes(), StandardCharsets.UTF_8);
            assertThat(err).endsWith("kitsuke wrap: stopped before it finished\n");
        } finally {
            p.destroyForcibly();
        }
        assertThat(out).doesNotExist();
    }
}
