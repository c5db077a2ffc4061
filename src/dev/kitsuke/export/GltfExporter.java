package dev.kitsuke.export;

import de.javagl.jgltf.model.GltfModel;
import de.javagl.jgltf.model.MaterialModel;
import de.javagl.jgltf.model.creation.GltfModelBuilder;
import de.javagl.jgltf.model.creation.MaterialBuilder;
import de.javagl.jgltf.model.creation.MeshPrimitiveBuilder;
import de.javagl.jgltf.model.impl.DefaultGltfModel;
import de.javagl.jgltf.model.impl.DefaultMeshModel;
import de.javagl.jgltf.model.impl.DefaultMeshPrimitiveModel;
import de.javagl.jgltf.model.impl.DefaultNodeModel;
import de.javagl.jgltf.model.impl.DefaultSceneModel;
import de.javagl.jgltf.model.io.GltfModelWriter;
import dev.kitsuke.io.AtomicFiles;
import dev.kitsuke.mesh.TriMesh;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.FloatBuffer;
import java.nio.IntBuffer;
import java.nio.file.Path;

/**
 * Writes the body and the garment as one glTF 2.0 binary file ({@code .glb}) through jgltf: a scene of
 * two nodes, {@value #BODY} and {@value #GARMENT}, each with a mesh of one triangle primitive with
 * {@code POSITION} and {@code NORMAL} (metres, +Y up as glTF wants); the garment also has
 * {@code TEXCOORD_0}, the pattern's rest coordinates in metres with v turned to point down as glTF's
 * does ({@code (u, 1 - v)}), so a fabric texture maps as in the OBJ export. Garment vertices on a seam
 * are split, one per piece ({@link CornerSplit}), with the welded vertex's normal so the seam shades
 * smooth. Both materials are double-sided (cloth is seen from inside too). The same input gives the
 * same bytes.
 */
public final class GltfExporter {
    /** Name of the body's node and mesh. */
    public static final String BODY = "body";
    /** Name of the garment's node and mesh. */
    public static final String GARMENT = "garment";

    private GltfExporter() {
    }

    /**
     * @param body    the body, metres
     * @param garment the garment, metres, or null for the body alone
     * @param file    the {@code .glb} to write
     * @throws IOException when it cannot be written (an older file is then left as it was)
     */
    public static void write(TriMesh body, GarmentSurface garment, Path file) throws IOException {
        byte[] bytes = toBytes(body, garment);
        AtomicFiles.write(file, bytes);
    }

    /**
     * @param body    the body, metres
     * @param garment the garment, or null
     * @return the {@code .glb} file's bytes
     * @throws IOException when jgltf fails to encode it
     */
    public static byte[] toBytes(TriMesh body, GarmentSurface garment) throws IOException {
        GltfModel model = model(body, garment);
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        new GltfModelWriter().writeBinary(model, out);
        return out.toByteArray();
    }

    /**
     * @param body    the body, metres
     * @param garment the garment, or null
     * @return the glTF model
     */
    static GltfModel model(TriMesh body, GarmentSurface garment) {
        DefaultSceneModel scene = new DefaultSceneModel();
        scene.addNode(node(BODY, MeshPrimitiveBuilder.create()
                .setIntIndices(IntBuffer.wrap(body.tri))
                .addPositions3D(FloatBuffer.wrap(body.pos))
                .addNormals3D(FloatBuffer.wrap(body.vertexNormals(new float[body.pos.length])))
                .setTriangles().build(), material(0.80f, 0.69f, 0.60f)));
        if (garment != null) {
            CornerSplit split = CornerSplit.of(garment.tri(), garment.cornerUv(), garment.vertexCount());
            float[] normals = TriMesh.vertexNormals(garment.pos(), garment.tri(), new float[garment.pos().length]);
            float[] uv = split.uv().clone();
            for (int i = 1; i < uv.length; i += 2) uv[i] = 1 - uv[i];
            scene.addNode(node(GARMENT, MeshPrimitiveBuilder.create()
                    .setIntIndices(IntBuffer.wrap(split.tri()))
                    .addPositions3D(FloatBuffer.wrap(split.gather(garment.pos(), 3)))
                    .addNormals3D(FloatBuffer.wrap(split.gather(normals, 3)))
                    .addTexCoords02D(FloatBuffer.wrap(uv))
                    .setTriangles().build(), material(0.35f, 0.55f, 0.85f)));
        }
        GltfModelBuilder builder = GltfModelBuilder.create();
        builder.addSceneModel(scene);
        DefaultGltfModel model = builder.build();
        model.getAssetModel().setGenerator("Kitsuke");
        return model;
    }

    private static DefaultNodeModel node(String name, DefaultMeshPrimitiveModel primitive, MaterialModel material) {
        primitive.setMaterialModel(material);
        DefaultMeshModel mesh = new DefaultMeshModel();
        mesh.setName(name);
        mesh.addMeshPrimitiveModel(primitive);
        DefaultNodeModel node = new DefaultNodeModel();
        node.setName(name);
        node.addMeshModel(mesh);
        return node;
    }

    private static MaterialModel material(float r, float g, float b) {
        return MaterialBuilder.create().setBaseColorFactor(r, g, b, 1f).setMetallicRoughnessFactors(0f, 0.9f)
                .setDoubleSided(true).build();
    }
}
