package dev.kitsuke.project;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.body.Body;
import dev.kitsuke.mesh.LengthUnit;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ProjectBodyLoaderTest {
    private static final Path BODY = Path.of("models/makehuman-default-apose.obj");

    @TempDir
    Path dir;

    @Test
    void aBodyFileIsNamedRelativeToTheProjectAndCheckedByItsHash() throws Exception {
        Path models = Files.createDirectories(dir.resolve("models"));
        Path obj = Files.copy(BODY, models.resolve("me.obj"));
        Path project = Files.createDirectories(dir.resolve("work")).resolve("p.kitsuke");
        BodyRef ref = BodyRef.ofFile(project, obj, LengthUnit.AUTO);
        assertThat(ref.file()).isEqualTo("../models/me.obj");
        assertThat(ref.resolve(project)).isEqualTo(obj.toAbsolutePath().normalize());
        ProjectWriter.write(Projects.minimal().withBody(ref), project);
        BodyRef read = ProjectReader.read(project).body();
        List<String> warnings = new ArrayList<>();
        Body body = ProjectBodyLoader.load(read, project, warnings);
        assertThat(body.mesh().vertexCount()).isGreaterThan(1000);
        assertThat(warnings).noneMatch(w -> w.contains("not the body file"));

        Files.writeString(obj, "# changed\n", java.nio.file.StandardOpenOption.APPEND);
        ProjectBodyLoader.load(read, project, warnings);
        assertThat(warnings).anyMatch(w -> w.contains("me.obj: not the body file the project was saved with"));

        Files.delete(obj);
        assertThatThrownBy(() -> ProjectBodyLoader.load(read, project, new ArrayList<>()))
                .isInstanceOfSatisfying(ProjectBodyLoader.MissingBodyException.class, e -> assertThat(e.expected()).isEqualTo(obj.toAbsolutePath()))
                .hasMessage(obj.toAbsolutePath() + ": no such file (the body of " + project + "; moved or deleted?)");
    }
}
