package dev.kitsuke.mesh;

import java.util.Arrays;

/**
 * A triangle mesh on packed arrays.
 * <ul>
 * <li>{@code pos}: #V*3, packed xyz (metres inside Kitsuke)</li>
 * <li>{@code tri}: #F*3, vertex indices, counter-clockwise seen from the front (outer) side</li>
 * <li>{@code uv}: #V*2 packed uv, or {@code null} when the mesh has no texture coordinates</li>
 * </ul>
 * The arrays are shared, not copied: treat them as read-only. Build a new mesh to change one.
 */
public final class TriMesh {
    /** #V*3, packed xyz. */
    public final float[] pos;
    /** #F*3, vertex indices. */
    public final int[] tri;
    /** #V*2, packed uv, or null. */
    public final float[] uv;

    /**
     * @param pos #V*3 packed xyz
     * @param tri #F*3 indices in [0, #V)
     * @param uv  #V*2 packed uv, or null
     * @throws IllegalArgumentException when the shapes or indices are inconsistent
     */
    public TriMesh(float[] pos, int[] tri, float[] uv) {
        if (pos.length % 3 != 0) throw new IllegalArgumentException("pos length " + pos.length + " is not a multiple of 3");
        if (tri.length % 3 != 0) throw new IllegalArgumentException("tri length " + tri.length + " is not a multiple of 3");
        if (uv != null && uv.length != pos.length / 3 * 2) throw new IllegalArgumentException("uv length " + uv.length + " is not 2*#V");
        int n = pos.length / 3;
        for (int i = 0; i < tri.length; i++) {
            if (tri[i] < 0 || tri[i] >= n) throw new IllegalArgumentException("tri[" + i + "] = " + tri[i] + " out of range 0.." + (n - 1));
        }
        this.pos = pos;
        this.tri = tri;
        this.uv = uv;
    }

    /**
     * A mesh without uv.
     *
     * @param pos #V*3 packed xyz
     * @param tri #F*3 indices in [0, #V)
     */
    public TriMesh(float[] pos, int[] tri) {
        this(pos, tri, null);
    }

    /** @return #V */
    public int vertexCount() {
        return pos.length / 3;
    }

    /** @return #F */
    public int triangleCount() {
        return tri.length / 3;
    }

    /**
     * Axis-aligned bounds.
     *
     * @param dest 6 floats: min xyz, max xyz
     * @return dest
     */
    public float[] bounds(float[] dest) {
        Arrays.fill(dest, 0, 3, Float.POSITIVE_INFINITY);
        Arrays.fill(dest, 3, 6, Float.NEGATIVE_INFINITY);
        for (int i = 0; i < pos.length; i += 3) {
            for (int k = 0; k < 3; k++) {
                dest[k] = Math.min(dest[k], pos[i + k]);
                dest[3 + k] = Math.max(dest[3 + k], pos[i + k]);
            }
        }
        return dest;
    }

    /**
     * A copy with every coordinate multiplied by {@code s}; uv is kept.
     *
     * @param s scale factor
     * @return the scaled mesh
     */
    public TriMesh scaled(float s) {
        float[] p = pos.clone();
        for (int i = 0; i < p.length; i++) p[i] *= s;
        return new TriMesh(p, tri, uv);
    }

    /**
     * Area-weighted vertex normals (unit length; zero for a vertex on no triangle of positive area).
     *
     * @param dest #V*3
     * @return dest
     */
    public float[] vertexNormals(float[] dest) {
        return vertexNormals(pos, tri, dest);
    }

    /**
     * Area-weighted vertex normals of packed arrays, for meshes whose positions change every frame
     * (cloth) without building a {@code TriMesh} each time. Allocation-free.
     *
     * @param pos  #V*3 packed xyz
     * @param tri  #F*3 indices into pos
     * @param dest #V*3 (at least pos.length), receives unit normals (zero where undefined)
     * @return dest
     */
    public static float[] vertexNormals(float[] pos, int[] tri, float[] dest) {
        Arrays.fill(dest, 0, pos.length, 0f);
        for (int f = 0; f < tri.length; f += 3) {
            int a = 3 * tri[f], b = 3 * tri[f + 1], c = 3 * tri[f + 2];
            double ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
            double vx = pos[c] - pos[a], vy = pos[c + 1] - pos[a + 1], vz = pos[c + 2] - pos[a + 2];
            // the cross product's length is twice the area: this is the area weighting
            float nx = (float) (uy * vz - uz * vy), ny = (float) (uz * vx - ux * vz), nz = (float) (ux * vy - uy * vx);
            add(dest, a, nx, ny, nz);
            add(dest, b, nx, ny, nz);
            add(dest, c, nx, ny, nz);
        }
        for (int i = 0; i < pos.length; i += 3) {
            double len = Math.sqrt(dest[i] * dest[i] + dest[i + 1] * dest[i + 1] + dest[i + 2] * dest[i + 2]);
            if (len > 0) {
                dest[i] /= len;
                dest[i + 1] /= len;
                dest[i + 2] /= len;
            }
        }
        return dest;
    }

    private static void add(float[] dest, int i, float x, float y, float z) {
        dest[i] += x;
        dest[i + 1] += y;
        dest[i + 2] += z;
    }

    /**
     * The sub-mesh of the given triangles, with unused vertices dropped and indices renumbered in
     * first-use order (deterministic).
     *
     * @param triangles indices of the triangles to keep, in the order to keep them
     * @return the sub-mesh
     */
    public TriMesh subMesh(int[] triangles) {
        int[] map = new int[vertexCount()];
        Arrays.fill(map, -1);
        int[] t = new int[triangles.length * 3];
        int nv = 0;
        for (int i = 0; i < triangles.length; i++) {
            for (int k = 0; k < 3; k++) {
                int v = tri[3 * triangles[i] + k];
                if (map[v] < 0) map[v] = nv++;
                t[3 * i + k] = map[v];
            }
        }
        float[] p = new float[nv * 3];
        float[] u = uv == null ? null : new float[nv * 2];
        for (int v = 0; v < map.length; v++) {
            if (map[v] < 0) continue;
            System.arraycopy(pos, 3 * v, p, 3 * map[v], 3);
            if (u != null) System.arraycopy(uv, 2 * v, u, 2 * map[v], 2);
        }
        return new TriMesh(p, t, u);
    }
}
