package dev.kitsuke.project;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.io.BadInputException;
import java.io.FilterOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ProjectRefusalTest {
    @TempDir
    Path dir;

    /** A stream that fails once it has passed on a given number of bytes, as a full disk or a killed write would. */
    private static OutputStream failingAfter(OutputStream out, long limit) {
        return new FilterOutputStream(out) {
            private long written;

            @Override
            public void write(int b) throws IOException {
                if (++written > limit) throw new IOException("simulated failure after " + limit + " bytes");
                out.write(b);
            }

            @Override
            public void write(byte[] b, int off, int len) throws IOException {
                int n = (int) Math.min(len, Math.max(0, limit - written));
                out.write(b, off, n);
                written += n;
                if (n < len) throw new IOException("simulated failure after " + limit + " bytes");
            }
        };
    }

    @Test
    void aSaveThatFailsMidwayLeavesThePreviousFileIntact() throws Exception {
        Path file = dir.resolve("work.kitsuke");
        ProjectWriter.write(Projects.minimal(), file);
        byte[] before = Files.readAllBytes(file);
        Project next = Projects.full(5);
        int size = ProjectWriter.toBytes(next).length;
        assertThatThrownBy(() -> ProjectWriter.write(next, file, out -> failingAfter(out, size / 2)))
                .isInstanceOf(IOException.class).hasMessageContaining("simulated");
        assertThat(Files.readAllBytes(file)).isEqualTo(before);
        try (Stream<Path> s = Files.list(dir)) {
            assertThat(s.map(p -> p.getFileName().toString())).containsExactly("work.kitsuke");
        }
        assertThat(ProjectReader.read(file)).isEqualTo(Projects.minimal());
    }

    @Test
    void aTruncatedFileIsRefusedNamingTheFileAndWhere() throws Exception {
        byte[] whole = ProjectWriter.toBytes(Projects.full(6));
        for (int cut : new int[] {0, 1, whole.length / 3, whole.length / 2, whole.length - 3}) {
            Path file = dir.resolve("cut" + cut + ".kitsuke");
            Files.write(file, java.util.Arrays.copyOf(whole, cut));
            assertThatThrownBy(() -> ProjectReader.read(file)).isInstanceOf(BadInputException.class)
                    .hasMessageStartingWith(file.toString()).hasMessageNotContaining("Exception");
        }
    }

    @Test
    void damagedContentIsRefusedNamingTheField() {
        String text = new String(ProjectWriter.toBytes(Projects.full(7)), StandardCharsets.UTF_8);
        assertRefused(text.replaceFirst("\"positions\" : \\[ ", "\"positions\": [ \"x\", ").replaceFirst("\"positions\": \\[ ", "\"positions\": [ \"x\", "),
                "garment.positions[0]: not a number");
        assertRefused(text.replaceFirst("\"radius\": [^,\\n]+", "\"radius\": -1.0"), "bones[0]");
        assertRefused(text.replaceFirst("\"wrapMillis\"", "\"wrapSeconds\""), "garment.wrapSeconds: unknown field");
        assertRefused(text.replaceFirst("\"pinned\": \\[ 0, 5, 17 \\]", "\"pinned\": [ 0, 5, 99999 ]"), "pinned vertex 99999 out of range");
        assertRefused(text.replaceFirst("\"pieceA\": 0", "\"pieceA\": 9"), "pattern: seam 0 refers to missing piece 9");
        assertRefused(text.replaceFirst("\"obj\": \"v 0", "\"obj\": \"v 1"), "body.obj: the embedded OBJ does not match its SHA-256");
        assertRefused(text.replaceFirst("\"growth\": \"from-cloth\"", "\"growth\": \"sideways\""), "settings.growth: 'sideways'");
        assertRefused(text.replaceFirst("\"version\": 1,", "\"version\": 1, \"version\": 1,"), "appears twice");
        assertRefused("[]", "not a Kitsuke project");
        assertRefused("{\"format\": \"something-else\", \"version\": 1}", "not a Kitsuke project");
        assertRefused(text + "{}", "more after the end");
    }

    @Test
    void aNewerSchemaIsRefused() {
        String text = new String(ProjectWriter.toBytes(Projects.minimal()), StandardCharsets.UTF_8)
                .replaceFirst("\"version\": 1", "\"version\": 2").replace("\"settings\"", "\"fabric\": {}, \"settings\"");
        assertRefused(text, "schema version 2 is newer than this Kitsuke reads (1)");
    }

    private void assertRefused(String text, String part) {
        assertThat(text).isNotEmpty();
        assertThatThrownBy(() -> ProjectReader.read(text.getBytes(StandardCharsets.UTF_8), "bad.kitsuke"))
                .isInstanceOf(BadInputException.class).hasMessageStartingWith("bad.kitsuke").hasMessageContaining(part);
    }
}
