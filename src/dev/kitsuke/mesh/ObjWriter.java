package dev.kitsuke.mesh;

import dev.kitsuke.io.AtomicFiles;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

/**
 * Writes a {@link TriMesh} as Wavefront OBJ: {@code v}, {@code vt} when the mesh has uv (one per
 * vertex, same index), and {@code f}. Numbers are written with {@link Float#toString}, so reading the
 * file back gives the same floats bit for bit. The file is written atomically.
 */
public final class ObjWriter {
    private ObjWriter() {
    }

    /**
     * @param mesh   the mesh
     * @param file   the target file
     * @param header comment lines written first (without the leading {@code #}); may be empty
     * @param mtl    a material library to reference and the material to use, or null: {@code {lib, material}}
     * @throws IOException when the file cannot be written
     */
    public static void write(TriMesh mesh, Path file, String[] header, String[] mtl) throws IOException {
        AtomicFiles.write(file, out -> {
            Writer w = new BufferedWriter(new OutputStreamWriter(out, StandardCharsets.UTF_8));
            write(mesh, w, header, mtl);
            w.flush();
        });
    }

    /**
     * Writes OBJ text to a writer.
     *
     * @param mesh   the mesh
     * @param w      the destination; flushed by the caller
     * @param header comment lines
     * @param mtl    {@code {lib, material}} or null
     * @throws IOException when writing fails
     */
    public static void write(TriMesh mesh, Writer w, String[] header, String[] mtl) throws IOException {
        for (String h : header) w.write("# " + h + "\n");
        if (mtl != null) w.write("mtllib " + mtl[0] + "\n");
        float[] p = mesh.pos;
        for (int i = 0; i < p.length; i += 3) {
            w.write("v " + p[i] + " " + p[i + 1] + " " + p[i + 2] + "\n");
        }
        if (mesh.uv != null) {
            for (int i = 0; i < mesh.uv.length; i += 2) w.write("vt " + mesh.uv[i] + " " + mesh.uv[i + 1] + "\n");
        }
        if (mtl != null) w.write("usemtl " + mtl[1] + "\n");
        int[] t = mesh.tri;
        boolean uv = mesh.uv != null;
        for (int i = 0; i < t.length; i += 3) {
            int a = t[i] + 1, b = t[i + 1] + 1, c = t[i + 2] + 1;
            w.write(uv ? "f " + a + "/" + a + " " + b + "/" + b + " " + c + "/" + c + "\n" : "f " + a + " " + b + " " + c + "\n");
        }
    }
}
