package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.io.BadInputException;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The window's lines for files that cannot be read or written name the file and a plain reason, never a class. */
class FailureLinesTest {
    @Test
    void ioFailuresAreSaidInWordsNamingTheFile() {
        Path f = Path.of("/data/shirt.kitsuke");
        assertThat(FailureLines.writing(f, new AccessDeniedException("/data/.shirt.kitsuke.tmp123")))
                .isEqualTo("/data/shirt.kitsuke: cannot write (permission denied)");
        assertThat(FailureLines.reading("/data/body.obj", new NoSuchFileException("/data/body.obj"))).isEqualTo("/data/body.obj: no such file");
        assertThat(FailureLines.reading("/data/body.obj", new UncheckedIOException(new AccessDeniedException("/data/body.obj"))))
                .isEqualTo("/data/body.obj: cannot read (permission denied)");
        assertThat(FailureLines.writing(f, new FileSystemException("/data/.tmp1", null, "No space left on device")))
                .isEqualTo("/data/shirt.kitsuke: cannot write (no space left on device)");
        assertThat(FailureLines.writing(f, new BadInputException("size", "must be WxH"))).isEqualTo("size: must be WxH");
    }

    @Test
    void aRealWriteIntoAFileAsIfAFolderNamesTheTarget(@TempDir Path dir) throws IOException {
        Path file = dir.resolve("plain");
        Files.writeString(file, "x");
        Path target = file.resolve("view.png");
        try {
            Files.writeString(target, "y");
            throw new AssertionError("wrote under a file");
        } catch (IOException e) {
            assertThat(FailureLines.writing(target, e)).isEqualTo(target + ": cannot write (a folder on the way is a file)");
        }
    }

    @Test
    void aDefectIsCalledInternalWithoutAClassNameAndItsTraceGoesToStandardError() {
        PrintStream err = System.err;
        ByteArrayOutputStream trace = new ByteArrayOutputStream();
        System.setErr(new PrintStream(trace, true, StandardCharsets.UTF_8));
        String line;
        try {
            line = FailureLines.writing(Path.of("a.glb"), new IllegalStateException("no buffer"));
        } finally {
            System.setErr(err);
        }
        assertThat(line).startsWith("a.glb: cannot write (an internal error").doesNotContain("IllegalStateException").doesNotContain("\n");
        assertThat(trace.toString(StandardCharsets.UTF_8)).contains("IllegalStateException: no buffer");
    }

    @Test
    void theFileAFailureNamesIsFound() {
        assertThat(FailureLines.fileOf(new NoSuchFileException("/a/body.obj"), "the body file")).isEqualTo("/a/body.obj");
        assertThat(FailureLines.fileOf(new IOException("disk"), "the body file")).isEqualTo("the body file");
    }
}
