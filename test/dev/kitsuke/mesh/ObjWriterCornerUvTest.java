package dev.kitsuke.mesh;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Per-corner texture coordinates: one vt per distinct (vertex, uv), faces as v/vt, groups. */
class ObjWriterCornerUvTest {
    @Test
    void aSeamVertexGetsOneVtPerPieceAndOthersOne(@TempDir Path dir) throws IOException {
        // two triangles sharing edge 1-2; vertex 2 has another rest point in the second piece
        float[] pos = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
        int[] tri = {0, 1, 2, 1, 3, 2};
        float[] uv = {0, 0, 1, 0, 0, 1, /* second piece */ 1, 0, 1, 1, 5, 5};
        StringWriter w = new StringWriter();
        ObjWriter.writeCornerUv(pos, tri, uv, new int[] {0, 1}, List.of("front piece", "back"), w, new String[] {"test"});
        List<String> lines = w.toString().lines().toList();
        assertThat(lines.stream().filter(l -> l.startsWith("vt ")).toList())
                .containsExactly("vt 0.0 0.0", "vt 1.0 0.0", "vt 0.0 1.0", "vt 1.0 1.0", "vt 5.0 5.0");
        assertThat(lines.stream().filter(l -> l.startsWith("f ") || l.startsWith("g ")).toList())
                .containsExactly("g front_piece", "f 1/1 2/2 3/3", "g back", "f 2/2 4/4 3/5");
        Path f = dir.resolve("m.obj");
        ObjWriter.writeCornerUv(pos, tri, uv, null, null, f, new String[0]);
        ObjFile back = ObjReader.read(f);
        assertThat(back.mesh().pos).containsExactly(pos);
        assertThat(back.mesh().tri).containsExactly(tri);
        assertThat(Files.readString(f)).doesNotContain("g ");
    }
}
