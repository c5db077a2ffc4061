package dev.kitsuke.export;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.io.BadInputException;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Sizes and target files the user gives: accepted as meant, or refused with one line naming the argument. */
class ExportArgumentsTest {
    @TempDir
    Path dir;

    @Test
    void parsesSizes() {
        assertThat(ImageSize.parse("1920x1080", "--size")).isEqualTo(new ImageSize(1920, 1080));
        assertThat(ImageSize.parse(" 640 X 480 ", "--size")).isEqualTo(new ImageSize(640, 480));
        assertThat(ImageSize.parse("800\u00d7600", "--size").toString()).isEqualTo("800x600");
    }

    @Test
    void refusesBadSizes() {
        for (String bad : new String[] {"", "800", "800x", "x600", "-800x600", "800x600x3", "8.5x600", "axb"}) {
            assertThatThrownBy(() -> ImageSize.parse(bad, "--size")).as(bad).isInstanceOf(BadInputException.class)
                    .hasMessageStartingWith("--size: expected WIDTHxHEIGHT").hasMessageNotContaining("\n");
        }
        assertThatThrownBy(() -> ImageSize.parse("8x600", "--size")).hasMessage("--size: each side must be 16..8192 pixels, got 8x600");
        assertThatThrownBy(() -> ImageSize.parse("9000x600", "--size")).hasMessageContaining("16..8192");
    }

    @Test
    void checksTargets() throws IOException {
        assertThat(ExportTarget.check(dir.resolve("a.OBJ"), ".obj", "--obj")).isEqualTo(dir.resolve("a.OBJ"));
        assertThat(ExportTarget.check(dir.resolve("new/sub/a.glb"), ".glb", "--glb")).isNotNull();
        assertThatThrownBy(() -> ExportTarget.check(dir.resolve("a.png"), ".obj", "--obj")).hasMessageContaining("--obj: ").hasMessageContaining("is not a .obj file name");
        assertThatThrownBy(() -> ExportTarget.check(dir.resolve(".obj"), ".obj", "--obj")).isInstanceOf(BadInputException.class);
        Path folder = Files.createDirectory(dir.resolve("f.svg"));
        assertThatThrownBy(() -> ExportTarget.check(folder, ".svg", "--svg")).hasMessageEndingWith("is a folder, not a file");
        Path file = Files.writeString(dir.resolve("plain"), "x");
        assertThatThrownBy(() -> ExportTarget.check(file.resolve("a.png"), ".png", "--png")).hasMessageEndingWith("is not a folder");
        assertThat(ExportTarget.withExtension(Path.of("x/shirt"), ".obj")).isEqualTo(Path.of("x/shirt.obj"));
        assertThat(ExportTarget.withExtension(Path.of("x/shirt.OBJ"), ".obj")).isEqualTo(Path.of("x/shirt.OBJ"));
    }

    @Test
    void splitsSeamVerticesOncePerDistinctUv() {
        // two triangles sharing edge 1-2; vertex 2's corners disagree (a seam), vertex 1's agree
        int[] tri = {0, 1, 2, 2, 1, 3};
        float[] uv = {0, 0, 1, 0, 0, 1, 5, 5, 1, 0, 1, 1};
        CornerSplit s = CornerSplit.of(tri, uv, 4);
        assertThat(s.source()).containsExactly(0, 1, 2, 2, 3);
        assertThat(s.tri()).containsExactly(0, 1, 2, 3, 1, 4);
        assertThat(s.uv()).containsExactly(0, 0, 1, 0, 0, 1, 5, 5, 1, 1);
        assertThat(s.gather(new float[] {10, 11, 12, 13}, 1)).containsExactly(10, 11, 12, 12, 13);
    }

    @Test
    void aRefinedClothGoesPieceByPieceAndUnknownPiecesOrNonFinitePositionsAreRefused() {
        dev.kitsuke.pattern.Pattern p = dev.kitsuke.pattern.DefaultPatterns.tshirt();
        dev.kitsuke.pattern.PatternMesh m = dev.kitsuke.pattern.PatternMesher.mesh(p, 0.05);
        int nf = m.triangleCount();
        // a refined cloth: the mesh's triangles, then one more of piece 0 after all the others
        int[] more = java.util.Arrays.copyOf(m.tri(), m.tri().length + 3);
        int[] piece = java.util.Arrays.copyOf(m.triPiece(), nf + 1);
        float[] uv = java.util.Arrays.copyOf(m.cornerUv(), 6 * nf + 6);
        System.arraycopy(m.tri(), 0, more, 3 * nf, 3);
        System.arraycopy(m.cornerUv(), 0, uv, 6 * nf, 6);
        GarmentSurface g = GarmentSurface.of(more, m.layoutPos(), piece, uv, p);
        int first = 0;
        while (first < nf && m.triPiece()[first] == 0) first++;
        assertThat(java.util.Arrays.copyOfRange(g.triPiece(), 0, first + 1)).containsOnly(0);
        assertThat(java.util.Arrays.copyOfRange(g.tri(), 3 * first, 3 * first + 3)).containsExactly(java.util.Arrays.copyOf(m.tri(), 3));
        for (int f = 1; f < g.triangleCount(); f++) assertThat(g.triPiece()[f]).isGreaterThanOrEqualTo(g.triPiece()[f - 1]);
        // the unrefined mesh keeps its order
        assertThat(GarmentSurface.of(m.tri(), m.layoutPos(), m.triPiece(), m.cornerUv(), p).tri()).containsExactly(m.tri());
        assertThatThrownBy(() -> GarmentSurface.of(more, m.layoutPos(), m.triPiece(), m.cornerUv(), p)).isInstanceOf(BadInputException.class)
                .hasMessageStartingWith("garment: the cloth was refined in a project that did not keep");
        float[] pos = m.layoutPos().clone();
        pos[4] = Float.NaN;
        assertThatThrownBy(() -> GarmentSurface.of(m.tri(), pos, m.triPiece(), m.cornerUv(), p)).isInstanceOf(BadInputException.class)
                .hasMessage("garment: positions are not finite; nothing exported");
    }
}
