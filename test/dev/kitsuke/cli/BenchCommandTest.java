package dev.kitsuke.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;

class BenchCommandTest {
    @Test
    void aBadPatternIsOneLineAndStatusTwo() {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int status = Main.run(new String[] {"bench", "--quick", "--include", "(["}, new PrintWriter(out), new PrintWriter(err));
        assertThat(status).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString().trim()).startsWith("--include: not a regular expression").doesNotContain("\n");
        assertThat(out.toString()).isEmpty();
    }

    @Test
    void aPatternThatMatchesNoBenchmarkNamesThemAllAndRunsNothing() {
        StringWriter out = new StringWriter(), err = new StringWriter();
        int status = Main.run(new String[] {"bench", "--quick", "--include", "ZZZnomatch"}, new PrintWriter(out), new PrintWriter(err));
        assertThat(status).isEqualTo(Main.EXIT_BAD_INPUT);
        assertThat(err.toString().trim()).startsWith("--include: no benchmark matches 'ZZZnomatch' (benchmarks: ")
                .contains("DragBenchmark.event, ").contains("WrapBenchmark.wrap)").doesNotContain("\n");
        assertThat(out.toString()).isEmpty();
    }

    @Test
    void helpNamesTheFigures() {
        StringWriter out = new StringWriter(), err = new StringWriter();
        assertThat(Main.run(new String[] {"bench", "--help"}, new PrintWriter(out), new PrintWriter(err))).isZero();
        assertThat(out.toString()).contains("--quick").contains("relaxNsPerVertex");
    }
}
