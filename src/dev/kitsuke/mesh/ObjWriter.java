package dev.kitsuke.mesh;

import dev.kitsuke.io.AtomicFiles;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;

/**
 * Writes a {@link TriMesh} as Wavefront OBJ: {@code v}, {@code vt} when the mesh has uv (one per
 * vertex, same index), and {@code f}. Numbers are written with {@link Float#toString}, so reading the
 * file back gives the same floats bit for bit. The file is written atomically.
 * <p>
 * {@link #writeCornerUv} writes texture coordinates given per triangle corner (a cloth vertex on a seam
 * has a rest point in each of its pieces): one {@code vt} per distinct (vertex, uv) pair, so a vertex
 * whose corners agree has a single one, and faces as {@code f v/vt}.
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

    /**
     * Writes a mesh with per-corner texture coordinates, atomically.
     *
     * @param pos      #V*3 positions
     * @param tri      #F*3 vertex indices
     * @param cornerUv #F*6 (u, v) of each triangle corner
     * @param triGroup #F group index of each triangle, or null for no groups; triangles of a group should be contiguous
     * @param groups   group names (a {@code g} line starts each run of a group), or null
     * @param file     the target file
     * @param header   comment lines written first (without the leading {@code #}); may be empty
     * @throws IOException when the file cannot be written
     */
    public static void writeCornerUv(float[] pos, int[] tri, float[] cornerUv, int[] triGroup, List<String> groups,
                                     Path file, String[] header) throws IOException {
        AtomicFiles.write(file, out -> {
            Writer w = new BufferedWriter(new OutputStreamWriter(out, StandardCharsets.UTF_8));
            writeCornerUv(pos, tri, cornerUv, triGroup, groups, w, header);
            w.flush();
        });
    }

    /**
     * Writes OBJ text with per-corner texture coordinates to a writer (see {@link #writeCornerUv(float[], int[],
     * float[], int[], List, Path, String[])}). {@code vt} lines come in order of first use by the faces.
     *
     * @param pos      #V*3 positions
     * @param tri      #F*3 vertex indices
     * @param cornerUv #F*6 (u, v) of each triangle corner
     * @param triGroup #F group index of each triangle, or null
     * @param groups   group names, or null
     * @param w        the destination; flushed by the caller
     * @param header   comment lines
     * @throws IOException when writing fails
     * @throws IllegalArgumentException when the arrays' lengths do not match
     */
    public static void writeCornerUv(float[] pos, int[] tri, float[] cornerUv, int[] triGroup, List<String> groups,
                                     Writer w, String[] header) throws IOException {
        writeCornerUv(pos, tri, cornerUv, triGroup, groups, w, header, null);
    }

    /**
     * Writes OBJ text with per-corner texture coordinates and a material (see {@link #writeCornerUv(float[], int[],
     * float[], int[], List, Writer, String[])}).
     *
     * @param pos      #V*3 positions
     * @param tri      #F*3 vertex indices
     * @param cornerUv #F*6 (u, v) of each triangle corner
     * @param triGroup #F group index of each triangle, or null
     * @param groups   group names, or null
     * @param w        the destination; flushed by the caller
     * @param header   comment lines
     * @param mtl      a material library to reference and the material every face uses, or null: {@code {lib, material}}
     * @throws IOException when writing fails
     * @throws IllegalArgumentException when the arrays' lengths do not match
     */
    public static void writeCornerUv(float[] pos, int[] tri, float[] cornerUv, int[] triGroup, List<String> groups,
                                     Writer w, String[] header, String[] mtl) throws IOException {
        int nf = tri.length / 3, nv = pos.length / 3;
        if (cornerUv.length != 6 * nf) throw new IllegalArgumentException("cornerUv needs 6 floats per triangle");
        if (triGroup != null && (triGroup.length != nf || groups == null)) throw new IllegalArgumentException("triGroup needs one group per triangle and names");
        // one vt per distinct (vertex, uv): a chain per vertex over the vt made for it so far
        int[] firstVt = new int[nv];
        Arrays.fill(firstVt, -1);
        int[] nextVt = new int[3 * nf];
        float[] vt = new float[6 * nf];
        int[] cornerVt = new int[3 * nf];
        int count = 0;
        for (int c = 0; c < 3 * nf; c++) {
            int v = tri[c];
            float u = cornerUv[2 * c], t = cornerUv[2 * c + 1];
            int found = -1;
            for (int k = firstVt[v]; k >= 0; k = nextVt[k]) {
                if (Float.floatToIntBits(vt[2 * k]) == Float.floatToIntBits(u) && Float.floatToIntBits(vt[2 * k + 1]) == Float.floatToIntBits(t)) {
                    found = k;
                    break;
                }
            }
            if (found < 0) {
                found = count++;
                vt[2 * found] = u;
                vt[2 * found + 1] = t;
                nextVt[found] = firstVt[v];
                firstVt[v] = found;
            }
            cornerVt[c] = found;
        }
        for (String h : header) w.write("# " + h + "\n");
        if (mtl != null) w.write("mtllib " + mtl[0] + "\n");
        for (int i = 0; i < pos.length; i += 3) w.write("v " + pos[i] + " " + pos[i + 1] + " " + pos[i + 2] + "\n");
        for (int k = 0; k < count; k++) w.write("vt " + vt[2 * k] + " " + vt[2 * k + 1] + "\n");
        if (mtl != null) w.write("usemtl " + mtl[1] + "\n");
        int group = -1;
        for (int f = 0; f < nf; f++) {
            if (triGroup != null && triGroup[f] != group) {
                group = triGroup[f];
                w.write("g " + groups.get(group).replaceAll("\\s+", "_") + "\n");
            }
            w.write("f");
            for (int k = 0; k < 3; k++) w.write(" " + (tri[3 * f + k] + 1) + "/" + (cornerVt[3 * f + k] + 1));
            w.write("\n");
        }
    }
}
