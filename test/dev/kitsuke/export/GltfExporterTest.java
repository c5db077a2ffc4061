package dev.kitsuke.export;

import static org.assertj.core.api.Assertions.assertThat;

import de.javagl.jgltf.model.AccessorFloatData;
import de.javagl.jgltf.model.AccessorModel;
import de.javagl.jgltf.model.GltfModel;
import de.javagl.jgltf.model.MeshModel;
import de.javagl.jgltf.model.MeshPrimitiveModel;
import de.javagl.jgltf.model.io.GltfModelReader;
import dev.kitsuke.mesh.TriMesh;
import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The {@code .glb} read back with jgltf: a binary glTF 2.0 file with two meshes, body and garment, whose
 * accessors have the right counts, bounds and values.
 */
class GltfExporterTest {
    private static final int TRIANGLES = 4;

    @TempDir
    Path dir;

    @Test
    void readsBackWithBodyAndGarmentMeshes() throws IOException {
        TriMesh body = TestGarments.body();
        GarmentSurface g = TestGarments.tshirt();
        Path file = dir.resolve("scene.glb");
        GltfExporter.write(body, g, file);

        ByteBuffer head = ByteBuffer.wrap(Files.readAllBytes(file)).order(ByteOrder.LITTLE_ENDIAN);
        assertThat(head.getInt(0)).as("magic glTF").isEqualTo(0x46546C67);
        assertThat(head.getInt(4)).as("version").isEqualTo(2);
        assertThat(head.getInt(8)).as("length").isEqualTo(Files.size(file));

        GltfModel m = new GltfModelReader().read(file);
        assertThat(m.getMeshModels()).extracting(MeshModel::getName).containsExactly(GltfExporter.BODY, GltfExporter.GARMENT);
        assertThat(m.getSceneModels()).hasSize(1);
        assertThat(m.getSceneModels().get(0).getNodeModels()).hasSize(2);

        MeshPrimitiveModel bp = only(m.getMeshModels().get(0));
        assertThat(bp.getMode()).isEqualTo(TRIANGLES);
        assertThat(bp.getAttributes().keySet()).containsExactlyInAnyOrder("POSITION", "NORMAL");
        assertThat(bp.getAttributes().get("POSITION").getCount()).isEqualTo(body.vertexCount());
        assertThat(bp.getAttributes().get("NORMAL").getCount()).isEqualTo(body.vertexCount());
        assertThat(bp.getIndices().getCount()).isEqualTo(body.tri.length);
        assertBounds(bp.getAttributes().get("POSITION"), body.bounds(new float[6]));

        MeshPrimitiveModel gp = only(m.getMeshModels().get(1));
        Map<String, AccessorModel> ga = gp.getAttributes();
        assertThat(ga.keySet()).containsExactlyInAnyOrder("POSITION", "NORMAL", "TEXCOORD_0");
        CornerSplit split = CornerSplit.of(g.tri(), g.cornerUv(), g.vertexCount());
        // the T-shirt's seams split their vertices, one per piece
        assertThat(split.vertexCount()).isGreaterThan(g.vertexCount());
        for (String a : ga.keySet()) assertThat(ga.get(a).getCount()).as(a).isEqualTo(split.vertexCount());
        assertThat(gp.getIndices().getCount()).isEqualTo(g.tri().length);
        assertBounds(ga.get("POSITION"), new TriMesh(g.pos(), g.tri()).bounds(new float[6]));
        assertThat(gp.getMaterialModel()).isNotNull();

        // every corner: the position of its cloth vertex and its rest uv with v turned down
        AccessorFloatData pos = (AccessorFloatData) ga.get("POSITION").getAccessorData();
        AccessorFloatData uv = (AccessorFloatData) ga.get("TEXCOORD_0").getAccessorData();
        AccessorModel idx = gp.getIndices();
        de.javagl.jgltf.model.AccessorIntData ind = (de.javagl.jgltf.model.AccessorIntData) idx.getAccessorData();
        for (int c = 0; c < g.tri().length; c++) {
            int s = ind.get(c), v = g.tri()[c];
            for (int k = 0; k < 3; k++) assertThat(pos.get(s, k)).isEqualTo(g.pos()[3 * v + k]);
            assertThat(uv.get(s, 0)).isEqualTo(g.cornerUv()[2 * c]);
            assertThat(uv.get(s, 1)).isEqualTo(1 - g.cornerUv()[2 * c + 1]);
        }
    }

    @Test
    void sameSceneSameBytesAndBodyAlone() throws IOException {
        TriMesh body = TestGarments.body();
        GarmentSurface g = TestGarments.tshirt();
        assertThat(GltfExporter.toBytes(body, g)).isEqualTo(GltfExporter.toBytes(body, g));
        Path file = dir.resolve("body.glb");
        GltfExporter.write(body, null, file);
        GltfModel m = new GltfModelReader().read(file);
        assertThat(m.getMeshModels()).extracting(MeshModel::getName).containsExactly(GltfExporter.BODY);
    }

    private static MeshPrimitiveModel only(MeshModel mesh) {
        assertThat(mesh.getMeshPrimitiveModels()).hasSize(1);
        return mesh.getMeshPrimitiveModels().get(0);
    }

    private static void assertBounds(AccessorModel a, float[] b) {
        assertThat(a.getMin()).isNotNull();
        assertThat(a.getMax()).isNotNull();
        for (int k = 0; k < 3; k++) {
            assertThat(a.getMin()[k].floatValue()).isEqualTo(b[k]);
            assertThat(a.getMax()[k].floatValue()).isEqualTo(b[3 + k]);
        }
    }
}
