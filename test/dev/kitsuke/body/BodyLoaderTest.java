package dev.kitsuke.body;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.ObjWriter;
import dev.kitsuke.mesh.TriMesh;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class BodyLoaderTest {
    private static final Path DEFAULT = TestBodies.root().resolve("models/makehuman-default-apose.obj");

    @Test
    void theDefaultBodyKeepsItsInnerShellsAndSaysSo() {
        List<String> warnings = new ArrayList<>();
        Body body = BodyLoader.load(DEFAULT, LengthUnit.AUTO, warnings);
        assertThat(body.shellCount()).isEqualTo(4);
        assertThat(body.mesh().triangleCount()).isEqualTo(27420);
        assertThat(warnings).hasSize(1);
        // the eyes sit partly inside the head, in their sockets; the mouth cavity in the mouth's pocket, outside the skin
        assertThat(warnings.get(0)).isEqualTo(DEFAULT + ": besides the body's outer surface there are 3 closed shells, 2 partly inside it"
                + " and 1 just outside it (as eyes in their sockets and a mouth cavity are); they are kept as body, so cloth keeps out of them too");
        // points in the eyes count as inside the body
        float[] b = body.bounds(new float[6]);
        assertThat(LengthUnit.height(body.mesh())).isEqualTo(b[4] - b[1], within(1e-6));
        // the built-in copy is the same body, but its known shells are nothing to tell a user who never chose it
        List<String> again = new ArrayList<>();
        Body builtIn = BodyLoader.loadDefault(again);
        assertThat(builtIn.mesh().triangleCount()).isEqualTo(27420);
        assertThat(builtIn.shellCount()).isEqualTo(4);
        assertThat(again).isEmpty();
    }

    @Test
    void aShellApartFromTheBodyIsSaidToBeApart(@TempDir Path dir) throws IOException {
        String obj = Files.readString(DEFAULT);
        long n = obj.lines().filter(l -> l.startsWith("v ")).count();
        // a tetrahedron half a metre beside the body, wound outward
        String tet = "v 0.6 1 0\nv 0.7 1 0\nv 0.6 1.1 0\nv 0.6 1 0.1\n"
                + String.format("f %d %d %d\nf %d %d %d\nf %d %d %d\nf %d %d %d\n", n + 1, n + 3, n + 2, n + 1, n + 2, n + 4,
                        n + 1, n + 4, n + 3, n + 2, n + 3, n + 4);
        Path f = Files.writeString(dir.resolve("with-box.obj"), obj + "\n" + tet);
        List<String> warnings = new ArrayList<>();
        BodyLoader.load(f, LengthUnit.M, warnings);
        assertThat(warnings).anyMatch(w -> w.startsWith(f + ": besides the body's outer surface there are 4 closed shells, 2 partly inside it,"
                + " 1 just outside it and 1 apart from it (over 2 cm away); they are kept as body, so cloth keeps out of them too: remove"));
    }

    /** Many small shells (a body exported with its buttons, teeth or hair clumps): each is placed against the outer one. */
    @Test
    void manyShellsAreEachPlaced(@TempDir Path dir) throws IOException {
        String obj = Files.readString(DEFAULT);
        long n = obj.lines().filter(l -> l.startsWith("v ")).count();
        StringBuilder more = new StringBuilder("\n");
        // 200 centimetre tetrahedra inside the trunk, 30 a metre beside the body
        for (int k = 0; k < 230; k++) {
            float x = k < 200 ? -0.05f + 0.01f * (k % 10) : 1.0f + 0.02f * (k - 200), y = k < 200 ? 1.0f + 0.01f * (k / 10) : 1, z = 0;
            more.append(String.format(java.util.Locale.ROOT, "v %f %f %f%nv %f %f %f%nv %f %f %f%nv %f %f %f%n",
                    x, y, z, x + 0.005f, y, z, x, y + 0.005f, z, x, y, z + 0.005f));
            long b = n + 4L * k;
            more.append(String.format("f %d %d %d%nf %d %d %d%nf %d %d %d%nf %d %d %d%n", b + 1, b + 3, b + 2, b + 1, b + 2, b + 4,
                    b + 1, b + 4, b + 3, b + 2, b + 3, b + 4));
        }
        Path f = Files.writeString(dir.resolve("with-buttons.obj"), obj + more);
        List<String> warnings = new ArrayList<>();
        Body body = BodyLoader.load(f, LengthUnit.M, warnings);
        assertThat(body.shellCount()).isEqualTo(234);
        assertThat(warnings).anyMatch(w -> w.startsWith(f + ": besides the body's outer surface there are 233 closed shells, 200 inside it,"
                + " 2 partly inside it, 1 just outside it and 30 apart from it (over 2 cm away)"));
    }

    @ParameterizedTest
    @CsvSource({"100, CM, cm", "1000, MM, mm", "10, DM, dm"})
    void scaledCopiesAreDetectedAndBroughtBackToMetres(float scale, LengthUnit unit, String symbol, @TempDir Path dir) throws IOException {
        TriMesh metres = BodyLoader.load(DEFAULT, LengthUnit.M, new ArrayList<>()).mesh();
        Path copy = dir.resolve("scaled.obj");
        ObjWriter.write(metres.scaled(scale), copy, new String[] {"scaled copy"}, null);
        List<String> warnings = new ArrayList<>();
        Body body = BodyLoader.load(copy, LengthUnit.AUTO, warnings);
        assertThat(LengthUnit.height(body.mesh())).isEqualTo(LengthUnit.height(metres), within(1e-4));
        assertThat(warnings.get(0)).contains("scaled.obj").contains("read as " + symbol).contains("1.63 m");
        // the unit given explicitly: no warning about the scale
        List<String> quiet = new ArrayList<>();
        Body explicit = BodyLoader.load(copy, unit, quiet);
        assertThat(LengthUnit.height(explicit.mesh())).isEqualTo(LengthUnit.height(metres), within(1e-4));
        assertThat(quiet).noneMatch(w -> w.contains("read as"));
    }

    @Test
    void anImplausibleHeightIsReported(@TempDir Path dir) throws IOException {
        TriMesh metres = BodyLoader.load(DEFAULT, LengthUnit.M, new ArrayList<>()).mesh();
        Path copy = dir.resolve("cm.obj");
        ObjWriter.write(metres.scaled(100), copy, new String[] {"in cm"}, null);
        List<String> warnings = new ArrayList<>();
        BodyLoader.load(copy, LengthUnit.M, warnings);
        assertThat(warnings).anyMatch(w -> w.contains("163 m tall read in m: no person is under 0.3 m or over 3.0 m"));
    }

    @Test
    void inwardFacingShellsAreTurnedOut(@TempDir Path dir) throws IOException {
        // a tetrahedron wound inward
        Path f = dir.resolve("inward.obj");
        Files.writeString(f, "v 0 0 0\nv 1 0 0\nv 0 1.5 0\nv 0 0 1\nf 1 4 2\nf 1 3 4\nf 1 2 3\nf 2 4 3\n", StandardCharsets.UTF_8);
        List<String> warnings = new ArrayList<>();
        Body body = BodyLoader.load(f, LengthUnit.M, warnings);
        assertThat(warnings).anyMatch(w -> w.contains("1 shell faced inward (negative volume) and was turned outward"));
        assertThat(body.inside(0.1f, 0.1f, 0.1f)).isTrue();
        assertThat(body.inside(1, 1, 1)).isFalse();
    }

    @Test
    void badFilesGiveOneLine(@TempDir Path dir) throws IOException {
        Path f = dir.resolve("bad.obj");
        Files.writeString(f, "v 0 0 0\nv 1 0 0\nf 1 2 7\n", StandardCharsets.UTF_8);
        assertThatThrownBy(() -> BodyLoader.load(f, LengthUnit.AUTO, new ArrayList<>()))
                .isInstanceOf(BadInputException.class).hasMessageStartingWith(f + ":3");
        assertThatThrownBy(() -> BodyLoader.load(dir.resolve("none.obj"), LengthUnit.AUTO, new ArrayList<>()))
                .isInstanceOf(BadInputException.class).hasMessageContaining("none.obj");
    }
}
