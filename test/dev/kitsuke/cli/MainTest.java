package dev.kitsuke.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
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
}
