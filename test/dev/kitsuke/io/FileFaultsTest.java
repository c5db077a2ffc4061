package dev.kitsuke.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileSystemException;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Read and write failures in words: no exception class names, no temporary files. */
class FileFaultsTest {
    @Test
    void aMissingFileOrAFolderIsNamedPlainly(@TempDir Path dir) {
        Path nope = dir.resolve("nope.json");
        assertThatThrownBy(() -> FileFaults.readAll(nope)).isInstanceOf(BadInputException.class).hasMessage(nope + ": no such file");
        assertThatThrownBy(() -> FileFaults.readAll(dir)).isInstanceOf(BadInputException.class).hasMessage(dir + ": is a folder, not a file");
    }

    @Test
    void otherReasonsAreWords() {
        assertThat(FileFaults.reading("a.obj", new AccessDeniedException("/x/a.obj")).getMessage()).isEqualTo("a.obj: cannot read (permission denied)");
        assertThat(FileFaults.reading("a.obj", new FileSystemException("/x/a.obj", null, "Input/output error")).getMessage())
                .isEqualTo("a.obj: cannot read (input/output error)");
        assertThat(FileFaults.reading("a.obj", new IOException()).getMessage()).isEqualTo("a.obj: cannot read (input/output error)");
    }

    @Test
    void writeFailuresNameTheTargetNotTheTemporaryFile(@TempDir Path dir) {
        Path target = dir.resolve("x.png");
        String m = FileFaults.writing(target, new NoSuchFileException(dir.resolve(".x.png.123.tmp").toString())).getMessage();
        assertThat(m).isEqualTo(target + ": cannot write (no new file can be made in " + dir + ")");
        assertThat(FileFaults.writing(dir, new FileSystemException("t", "u", "Is a directory")).getMessage()).isEqualTo(dir + ": is a folder, not a file");
        assertThat(FileFaults.writing(target, new FileSystemException("t", null, "Read-only file system")).getMessage())
                .isEqualTo(target + ": cannot write (read-only file system)");
    }

    @Test
    void aFileWhereAFolderShouldBeIsNamedAsTheWriteCheckNamesIt(@TempDir Path dir) throws java.io.IOException {
        Path plain = java.nio.file.Files.writeString(dir.resolve("plain"), "x");
        Path target = plain.resolve("x.png");
        try {
            dev.kitsuke.io.AtomicFiles.write(target, new byte[] {1});
            throw new AssertionError("wrote below a file");
        } catch (java.io.IOException e) {
            String expected = target + ": cannot write (" + plain + " is not a folder)";
            assertThat(FileFaults.writing(target, e).getMessage()).isEqualTo(expected);
            assertThatThrownBy(() -> FileFaults.checkWritable(target)).hasMessage(expected);
        }
    }
}
