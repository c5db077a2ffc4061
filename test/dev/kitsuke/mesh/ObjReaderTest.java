package dev.kitsuke.mesh;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.io.BadInputException;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;

/** Reading OBJ: what is accepted, and one line naming file and line for every fault. */
class ObjReaderTest {
    private static ObjFile read(String text) {
        return ObjReader.read(text.getBytes(StandardCharsets.UTF_8), "t.obj");
    }

    static Stream<Arguments> badFiles() {
        return Stream.of(
                Arguments.of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "t.obj:4: vertex index 4 out of range (3 defined so far)"),
                Arguments.of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", "t.obj:4: vertex index 0 out of range (3 defined so far)"),
                Arguments.of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -4 -2 -1\n", "t.obj:4: vertex index -4 out of range (3 defined so far)"),
                Arguments.of("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/2 3/1\n", "t.obj:5: texture coordinate index 2 out of range (1 defined so far)"),
                Arguments.of("v 0 0 0\nv 1 NaN 0\nv 0 1 0\nf 1 2 3\n", "t.obj:2: coordinate is NaN (not finite)"),
                Arguments.of("v 0 0 0\nv 1 0 0\nv 0 1 Infinity\nf 1 2 3\n", "t.obj:3: coordinate is Infinity (not finite)"),
                Arguments.of("v 0 0 0\nv 1 0 0\nv 0 1 -inf\nf 1 2 3\n", "t.obj:3: coordinate is -inf (not finite)"),
                Arguments.of("v 0 0 0\nv 1 0 1e39\nv 0 1 0\nf 1 2 3\n", "t.obj:2: coordinate is 1e39 (not finite)"),
                Arguments.of("v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", "t.obj:2: missing coordinates: vertex needs x y z"),
                Arguments.of("v 0 0 0\nv 1 0 zero\n", "t.obj:2: bad number 'zero'"),
                Arguments.of("v 0 0 0\nv 1 0 0\nf 1 2\n", "t.obj:3: face needs at least 3 vertices, has 2"),
                Arguments.of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 x 3\n", "t.obj:4: bad vertex index 'x'"),
                Arguments.of("# nothing but a comment\n", "t.obj: empty mesh (no vertices): no 'v' lines, so not a Wavefront OBJ mesh"),
                Arguments.of("", "t.obj: empty mesh (no vertices): no 'v' lines, so not a Wavefront OBJ mesh"),
                Arguments.of("v 0 0 0\nv 1 0 0\nv 0 1 0\n", "t.obj: empty mesh (no faces)"));
    }

    @ParameterizedTest
    @MethodSource("badFiles")
    void eachFaultIsOneLineNamingFileAndLine(String text, String message) {
        assertThatThrownBy(() -> read(text))
                .isInstanceOf(BadInputException.class)
                .hasMessage(message)
                .hasMessageNotContaining("\n");
    }

    @Test
    void binaryContentIsNotText() {
        byte[] png = {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13};
        assertThatThrownBy(() -> ObjReader.read(png, "picture.obj"))
                .isInstanceOf(BadInputException.class).hasMessage("picture.obj: not a text file (NUL byte at offset 8)");
        byte[] latin1 = "v 0 0 0 # caf\u00e9\n".getBytes(StandardCharsets.ISO_8859_1);
        assertThatThrownBy(() -> ObjReader.read(latin1, "l.obj")).hasMessage("l.obj: not a text file (invalid UTF-8)");
    }

    @Test
    void aMissingFileIsNamed(@org.junit.jupiter.api.io.TempDir Path dir) {
        Path f = dir.resolve("none.obj");
        assertThatThrownBy(() -> ObjReader.read(f)).isInstanceOf(BadInputException.class).hasMessage(f + ": no such file");
    }

    @Test
    void quadsAndNgonsAreFanTriangulated() {
        ObjFile f = read("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv -1 0.5 0\nf 1 2 3 4\nf 1 4 5\nf 5 1 2 3 4\n");
        assertThat(f.polygons()).isEqualTo(3);
        assertThat(f.mesh().tri).containsExactly(0, 1, 2, 0, 2, 3, 0, 3, 4, 4, 0, 1, 4, 1, 2, 4, 2, 3);
    }

    @Test
    void negativeIndicesCountBackFromTheLastVertex() {
        ObjFile f = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nf -4 -3 -1\n");
        assertThat(f.mesh().tri).containsExactly(0, 1, 2, 0, 1, 3);
    }

    @Test
    void groupsAndObjectsNameTheTrianglesThatFollow() {
        ObjFile f = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\ng left arm\nf 1 2 3\no body\nf 1 3 2 \ng left arm\nf 3 2 1\n");
        assertThat(f.groups()).containsExactly("default", "left arm", "body");
        assertThat(f.triGroup()).containsExactly(0, 1, 2, 1);
    }

    @Test
    void crlfCommentsAndOtherStatementsDoNotChangeTheMesh() {
        String lf = "# cube corner\nmtllib x.mtl\nv 0 0 0\nv 1 0 0 # inline\nv 0 1 0\nvn 0 0 1\ns off\nusemtl skin\nf 1//1 2//1 3//1\n";
        ObjFile a = read(lf), b = read(lf.replace("\n", "\r\n"));
        assertThat(b.mesh().pos).containsExactly(a.mesh().pos);
        assertThat(b.mesh().tri).containsExactly(a.mesh().tri);
        assertThat(a.mesh().pos).containsExactly(0, 0, 0, 1, 0, 0, 0, 1, 0);
    }

    @Test
    void texturesBecomePerVertexUvWhenConsistent() {
        ObjFile f = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 0.5 0\nvt 0 0.25\nf 1/1 2/2 3/3\n");
        assertThat(f.mesh().uv).containsExactly(0f, 0f, 0.5f, 0f, 0f, 0.25f);
        // a vertex with two different uv (a texture seam) leaves the mesh without per-vertex uv
        ObjFile seam = read("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nvt 0.9 0.9\nf 1/1 2/2 3/3\nf 2/4 4/2 3/3\n");
        assertThat(seam.mesh().uv).isNull();
    }

    static List<Path> bodies() throws IOException {
        List<Path> out = new ArrayList<>();
        Path shared = Path.of(System.getProperty("user.dir")).resolve("../shared/models");
        for (Path dir : new Path[] {Path.of("models"), shared}) {
            if (!Files.isDirectory(dir)) continue;
            try (Stream<Path> s = Files.list(dir)) {
                s.filter(p -> p.toString().endsWith(".obj")).sorted().forEach(out::add);
            }
        }
        return out;
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void everyBodyReadsIntoAValidFiniteMesh(Path file) {
        TriMesh m = ObjReader.read(file).mesh();
        assertThat(m.vertexCount()).isGreaterThan(1000);
        assertThat(m.triangleCount()).isGreaterThan(1000);
        for (float v : m.pos) assertThat(Float.isFinite(v)).isTrue();
        float[] b = m.bounds(new float[6]);
        // metres, +Y up: a person between 1 and 2.2 m tall standing on y = 0 or near it
        assertThat(b[4] - b[1]).isBetween(1f, 2.2f);
    }
}
