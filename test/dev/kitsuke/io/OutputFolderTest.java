package dev.kitsuke.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.TimeUnit;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.condition.DisabledOnOs;
import org.junit.jupiter.api.condition.OS;
import org.junit.jupiter.api.io.TempDir;

class OutputFolderTest {
    @TempDir
    Path dir;

    private String[] listing(Path p) throws IOException {
        try (Stream<Path> s = Files.list(p)) {
            return s.map(f -> f.getFileName().toString()).sorted().toArray(String[]::new);
        }
    }

    @Test
    void aNewTargetAppearsWithAllItsFilesAtCommitAndMissingParentsAreMadeThen() throws IOException {
        Path target = dir.resolve("a/b/out");
        try (OutputFolder out = OutputFolder.stage(target)) {
            AtomicFiles.write(out.file("x.txt"), "x".getBytes());
            AtomicFiles.write(out.file("y.txt"), "y".getBytes());
            assertThat(dir.resolve("a")).doesNotExist();
            out.commit();
        }
        assertThat(listing(target)).containsExactly("x.txt", "y.txt");
        assertThat(listing(dir)).containsExactly("a");
    }

    @Test
    void anExistingTargetGetsNewVersionsAndKeepsOtherFiles() throws IOException {
        Path target = Files.createDirectory(dir.resolve("out"));
        Files.writeString(target.resolve("x.txt"), "old");
        Files.writeString(target.resolve("keep.txt"), "keep");
        try (OutputFolder out = OutputFolder.stage(target)) {
            AtomicFiles.write(out.file("x.txt"), "new".getBytes());
            out.commit();
        }
        assertThat(listing(target)).containsExactly("keep.txt", "x.txt");
        assertThat(Files.readString(target.resolve("x.txt"))).isEqualTo("new");
        assertThat(listing(dir)).containsExactly("out");
    }

    @Test
    void closingWithoutCommitLeavesNothing() throws IOException {
        Path target = dir.resolve("out");
        try (OutputFolder out = OutputFolder.stage(target)) {
            AtomicFiles.write(out.file("x.txt"), "x".getBytes());
        }
        assertThat(listing(dir)).isEmpty();
    }

    /** A program killed (SIGTERM) while it writes into the staging folder leaves none behind. */
    @Test
    @DisabledOnOs(OS.WINDOWS)
    void aProgramKilledBeforeTheCommitLeavesNoStagingFolder() throws Exception {
        Path target = dir.resolve("out");
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        Process p = new ProcessBuilder(java, "-cp", System.getProperty("java.class.path"), StagingHolder.class.getName(), target.toString())
                .redirectErrorStream(true).start();
        try (var lines = new BufferedReader(new InputStreamReader(p.getInputStream()))) {
            assertThat(lines.readLine()).isEqualTo("staged");
            try (Stream<Path> s = Files.list(dir)) {
                assertThat(s.toList()).hasSize(1);
            }
            p.destroy();
            assertThat(p.waitFor(30, TimeUnit.SECONDS)).isTrue();
        }
        try (Stream<Path> s = Files.list(dir)) {
            assertThat(s.toList()).isEmpty();
        }
    }

    /** Stages a folder with a file in it, says so, then waits to be killed. */
    static final class StagingHolder {
        public static void main(String[] args) throws Exception {
            OutputFolder out = OutputFolder.stage(Path.of(args[0]));
            Files.writeString(out.file("metrics.json"), "{}");
            System.out.println("staged");
            System.out.flush();
            Thread.sleep(60_000);
        }
    }

    @Test
    void aFileInTheWayIsBadInput() throws IOException {
        Path target = Files.writeString(dir.resolve("out"), "a file");
        assertThatThrownBy(() -> OutputFolder.stage(target)).isInstanceOf(BadInputException.class).hasMessage(target + ": is a file, not a folder");
        assertThatThrownBy(() -> OutputFolder.stage(target.resolve("sub"))).isInstanceOf(BadInputException.class)
                .hasMessageContaining("which is not a folder");
        assertThat(listing(dir)).containsExactly("out");
    }
}
