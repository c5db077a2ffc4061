package dev.kitsuke.project;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RecoveryFilesTest {
    @TempDir
    Path dir;

    @Test
    void recoveryFilesAreFoundNewestFirstAndTiedToTheirProjects() throws Exception {
        Path user = dir.resolve("user"), work = Files.createDirectories(dir.resolve("work"));
        Path project = work.resolve("shirt.kitsuke");
        Path beside = RecoveryFiles.beside(project), mine = RecoveryFiles.untitled(user, 1), other = RecoveryFiles.untitled(user, 2);
        assertThat(beside.getFileName().toString()).isEqualTo("shirt.kitsuke.recovery");
        assertThat(RecoveryFiles.find(user, List.of(project), null)).isEmpty();

        RecoveryFiles.write(Projects.minimal(), beside);
        RecoveryFiles.write(Projects.full(9), other);
        RecoveryFiles.write(Projects.minimal(), mine);
        Files.setLastModifiedTime(beside, FileTime.fromMillis(3_000_000));
        Files.setLastModifiedTime(other, FileTime.fromMillis(2_000_000));
        Files.setLastModifiedTime(mine, FileTime.fromMillis(1_000_000));
        List<Path> found = RecoveryFiles.find(user, List.of(project, project), mine);
        assertThat(found).containsExactly(beside.toAbsolutePath(), other.toAbsolutePath());
        assertThat(RecoveryFiles.projectOf(found.get(0))).isEqualTo(project.toAbsolutePath());
        assertThat(RecoveryFiles.projectOf(found.get(1))).isNull();
        assertThat(ProjectReader.read(found.get(1))).isEqualTo(Projects.full(9));

        assertThat(RecoveryFiles.delete(beside)).isTrue();
        assertThat(RecoveryFiles.delete(beside)).isFalse();
        assertThat(RecoveryFiles.find(user, List.of(project), null)).containsExactly(other.toAbsolutePath(), mine.toAbsolutePath());
    }
}
