package dev.kitsuke.project;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.io.ImportedPattern;
import dev.kitsuke.pattern.io.PatternFiles;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** A scenario may name a project as its pattern: PatternFiles reads the project's pattern, points in layout coordinates. */
class ProjectPatternFileTest {
    @TempDir
    Path dir;

    @Test
    void aProjectsPatternReadsWithLayoutCoordinatesAsFileCoordinates() throws Exception {
        Project p = Projects.full(8);
        Path file = dir.resolve("shirt.kitsuke");
        ProjectWriter.write(p, file);
        ImportedPattern imported = PatternFiles.readImported(file, true);
        assertThat(imported.pattern()).isEqualTo(p.pattern());
        for (int i = 0; i < p.pattern().pieces().size(); i++) {
            Piece pc = p.pattern().pieces().get(i);
            double[] layout = pc.toLayout(0.05, 0.12, new double[2]);
            double[] back = imported.toPiece(i, layout[0], layout[1], new double[2]);
            assertThat(back[0]).isCloseTo(0.05, org.assertj.core.data.Offset.offset(1e-12));
            assertThat(back[1]).isCloseTo(0.12, org.assertj.core.data.Offset.offset(1e-12));
        }
    }
}
