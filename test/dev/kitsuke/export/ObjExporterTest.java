package dev.kitsuke.export;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.ObjFile;
import dev.kitsuke.mesh.ObjReader;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The garment OBJ re-imports with the cloth's vertices, its corner uv bit for bit, its pieces and its material. */
class ObjExporterTest {
    @TempDir
    Path dir;

    @Test
    void reimportsWithTheSameVerticesUvAndPieces() throws IOException {
        GarmentSurface g = TestGarments.tshirt();
        Path obj = dir.resolve("shirt.obj");
        Path mtl = ObjExporter.write(g, obj, LengthUnit.M);
        assertThat(mtl).isEqualTo(dir.resolve("shirt.mtl"));
        ObjFile back = ObjReader.read(obj);
        assertThat(back.mesh().vertexCount()).isEqualTo(g.vertexCount());
        assertThat(back.mesh().tri).containsExactly(g.tri());
        assertThat(back.mesh().pos).containsExactly(g.pos());
        assertThat(back.cornerUv()).containsExactly(g.cornerUv());
        // a seam vertex has a vt in each piece, so no single uv per vertex
        assertThat(back.mesh().uv).isNull();
        assertThat(back.groups()).containsExactlyElementsOf(g.pieceNames().stream().map(n -> n.replaceAll("\\s+", "_")).toList());
        for (int f = 0; f < g.triangleCount(); f++) assertThat(back.groups().get(back.triGroup()[f])).isEqualTo(back.groups().get(g.triPiece()[f]));
        String text = Files.readString(obj);
        assertThat(text).contains("mtllib shirt.mtl\n").contains("usemtl " + ObjExporter.MATERIAL + "\n");
        assertThat(text.indexOf("usemtl")).isLessThan(text.indexOf("\nf "));
        List<String> lib = Files.readAllLines(mtl);
        assertThat(lib).contains("newmtl " + ObjExporter.MATERIAL, "map_Kd " + ObjExporter.TEXTURE);
    }

    @Test
    void writesPositionsInTheAskedUnitAndUvInMetres() throws IOException {
        GarmentSurface g = TestGarments.tshirt();
        Path obj = dir.resolve("cm.obj");
        ObjExporter.write(g, obj, LengthUnit.CM);
        ObjFile back = ObjReader.read(obj);
        for (int i = 0; i < g.pos().length; i++) assertThat(back.mesh().pos[i]).isEqualTo(g.pos()[i] * 100f);
        assertThat(back.cornerUv()).containsExactly(g.cornerUv());
    }

    @Test
    void sameGarmentSameBytes() throws IOException {
        GarmentSurface g = TestGarments.tshirt();
        ObjExporter.write(g, dir.resolve("a.obj"), LengthUnit.M);
        ObjExporter.write(g, dir.resolve("b.obj"), LengthUnit.M);
        assertThat(Files.readString(dir.resolve("b.obj")).replace("b.mtl", "a.mtl")).isEqualTo(Files.readString(dir.resolve("a.obj")));
    }
}
