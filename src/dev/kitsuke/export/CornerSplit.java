package dev.kitsuke.export;

import java.util.Arrays;

/**
 * A mesh whose texture coordinates are given per triangle corner, turned into one with one uv per
 * vertex (as glTF needs): a vertex whose corners carry different uv (a seam between two pieces) becomes
 * one vertex per distinct uv. Split vertices come in order of first use by the triangles.
 *
 * @param source #S the original vertex each split vertex copies
 * @param uv     #S*2 its (u, v)
 * @param tri    #F*3 triangles over the split vertices, in the original order and winding
 */
public record CornerSplit(int[] source, float[] uv, int[] tri) {
    /**
     * @param tri      #F*3 vertex indices into #V vertices
     * @param cornerUv #F*6 (u, v) of each corner
     * @param vertexCount #V
     * @return the split mesh
     */
    public static CornerSplit of(int[] tri, float[] cornerUv, int vertexCount) {
        int corners = tri.length;
        // per original vertex, a chain over the split vertices made for it so far
        int[] first = new int[vertexCount];
        Arrays.fill(first, -1);
        int[] next = new int[corners];
        int[] source = new int[corners];
        float[] uv = new float[2 * corners];
        int[] out = new int[corners];
        int count = 0;
        for (int c = 0; c < corners; c++) {
            int v = tri[c];
            int u = Float.floatToIntBits(cornerUv[2 * c]), t = Float.floatToIntBits(cornerUv[2 * c + 1]);
            int found = -1;
            for (int k = first[v]; k >= 0; k = next[k]) {
                if (Float.floatToIntBits(uv[2 * k]) == u && Float.floatToIntBits(uv[2 * k + 1]) == t) {
                    found = k;
                    break;
                }
            }
            if (found < 0) {
                found = count++;
                source[found] = v;
                uv[2 * found] = cornerUv[2 * c];
                uv[2 * found + 1] = cornerUv[2 * c + 1];
                next[found] = first[v];
                first[v] = found;
            }
            out[c] = found;
        }
        return new CornerSplit(Arrays.copyOf(source, count), Arrays.copyOf(uv, 2 * count), out);
    }

    /** @return #S */
    public int vertexCount() {
        return source.length;
    }

    /**
     * Copies per-vertex values of the original mesh onto the split vertices.
     *
     * @param values #V*n
     * @param n      values per vertex
     * @return #S*n
     */
    public float[] gather(float[] values, int n) {
        float[] dest = new float[source.length * n];
        for (int s = 0; s < source.length; s++) System.arraycopy(values, source[s] * n, dest, s * n, n);
        return dest;
    }
}
