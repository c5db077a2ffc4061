package dev.kitsuke.cloth;

import dev.kitsuke.mesh.MeshTopology;
import dev.kitsuke.mesh.TriMesh;
import java.util.Arrays;

/**
 * The immutable part of a cloth: its triangles, their rest shapes, edges, bending pairs and per-vertex
 * weights, computed once by a {@link Builder} and shared by every {@link ClothState} (undo snapshots
 * included). Rest coordinates are in metres, per triangle corner, in the frame of the corner's piece:
 * a vertex welded across a seam has a different rest point in each piece.
 * <p>
 * All arrays are shared, not copied: treat them as read-only.
 * <ul>
 * <li>{@code tri}: #F*3 vertex indices, counter-clockwise seen from the front (outer) side</li>
 * <li>{@code restUv}: #F*6 rest (u, v) of each corner, metres</li>
 * <li>{@code restLocal}: #F*6 rest corners minus the rest centroid (the shape that is matched)</li>
 * <li>{@code restInv}: #F*4 inverse of the rest edge matrix [u1-u0, u2-u0] (row-major 2x2), so the
 *     deformation gradient of a triangle is [p1-p0, p2-p0] times it</li>
 * <li>{@code restArea}: #F rest area (positive: rest triangles are counter-clockwise)</li>
 * <li>{@code restShape}: #F*5 what shape matching reads per triangle, in one stream: corners 1 and 2 of
 *     {@code restLocal} (u1, v1, u2, v2; corner 0 is minus their sum) and the rest area</li>
 * <li>{@code edges}: #E*2 vertex pairs (smaller first, sorted); {@code edgeTris}: #E*2 (-1 where none)</li>
 * <li>{@code restLength}: #E rest length (mean over the edge's triangles)</li>
 * <li>{@code seamEdge}: #E whether the two triangles of an interior edge disagree on its rest corners
 *     (a welded seam between pieces)</li>
 * <li>{@code bendPairs}: #B*4 per interior edge: hinge vertices a, b and the opposite vertices c, d</li>
 * <li>{@code bendTris}: #B*2 per interior edge: the triangle holding c, then the one holding d</li>
 * <li>{@code vertexArea}: #V a third of the rest area of each triangle on the vertex (lumped area)</li>
 * <li>{@code invTriWeight}: #V 1 / (sum of rest areas of the triangles on the vertex), 0 if none</li>
 * <li>{@code invBendCount}: #V 1 / (number of bending pairs touching the vertex), 0 if none</li>
 * <li>{@code vertexTriStart}/{@code vertexTris}: CSR lists of the triangles on each vertex</li>
 * <li>{@code level}: #F √3-refinement generation of each triangle (0 for the meshed pattern)</li>
 * <li>{@code pendingCorner}: #F the corner holding the centroid of a triangle made by a 1-to-3 split whose
 *     old edge (opposite that corner) is not flipped yet, else -1 (see {@link Sqrt3Refiner})</li>
 * </ul>
 */
public final class ClothModel {
    /** #V. */
    public final int vertexCount;
    /** #F*3 vertex indices. */
    public final int[] tri;
    /** #F*6 rest (u, v) per corner, metres. */
    public final float[] restUv;
    /** #F*6 rest corners relative to the rest centroid. */
    public final float[] restLocal;
    /** #F*4 inverse rest edge matrices, row-major. */
    public final float[] restInv;
    /** #F rest areas. */
    public final float[] restArea;
    /** #F*5 rest corners 1 and 2 relative to the rest centroid, then the rest area. */
    public final float[] restShape;
    /** #E*2 vertex pairs. */
    public final int[] edges;
    /** #E*2 triangles on each edge, -1 where none. */
    public final int[] edgeTris;
    /** #E rest lengths. */
    public final float[] restLength;
    /** #E whether an interior edge is a seam between pieces. */
    public final boolean[] seamEdge;
    /** #B*4 hinge a, hinge b, opposite c, opposite d. */
    public final int[] bendPairs;
    /** #B*2 triangle with c, triangle with d. */
    public final int[] bendTris;
    /** #V lumped rest area. */
    public final float[] vertexArea;
    /** #V reciprocal of the summed rest area of the vertex's triangles. */
    public final float[] invTriWeight;
    /** #V reciprocal of the number of bending pairs touching the vertex. */
    public final float[] invBendCount;
    /** #V+1 offsets into {@link #vertexTris}. */
    public final int[] vertexTriStart;
    /** Triangles on each vertex, CSR order. */
    public final int[] vertexTris;
    /** #F refinement generation. */
    public final int[] level;
    /** #F centroid corner of a triangle with an unflipped old edge, or -1. */
    public final int[] pendingCorner;
    /** The connectivity this model was built from. */
    public final MeshTopology topology;

    private ClothModel(Builder b) {
        int nf = b.tri.length / 3;
        vertexCount = b.vertexCount;
        tri = b.tri;
        restUv = b.cornerUv;
        level = b.level != null ? b.level : new int[nf];
        pendingCorner = b.pendingCorner != null ? b.pendingCorner : filled(nf, -1);
        restLocal = new float[nf * 6];
        restInv = new float[nf * 4];
        restArea = new float[nf];
        restShape = new float[nf * 5];
        for (int f = 0; f < nf; f++) restFrame(f);
        topology = new MeshTopology(new TriMesh(new float[vertexCount * 3], tri));
        edges = topology.edges;
        edgeTris = topology.edgeTris;
        int ne = topology.edgeCount();
        restLength = new float[ne];
        seamEdge = new boolean[ne];
        int[] pairs = new int[ne * 4];
        int[] pairTris = new int[ne * 2];
        int nb = 0;
        for (int e = 0; e < ne; e++) {
            int f0 = edgeTris[2 * e], f1 = edgeTris[2 * e + 1];
            int a = edges[2 * e], c = edges[2 * e + 1];
            double l0 = restDistance(f0, a, c);
            if (f1 < 0) {
                restLength[e] = (float) l0;
                continue;
            }
            restLength[e] = (float) (0.5 * (l0 + restDistance(f1, a, c)));
            seamEdge[e] = !sameRest(f0, f1, a) || !sameRest(f0, f1, c);
            // the hinge runs the way f0 runs it, so c is left of a->b in f0 and d is left of b->a in f1
            int k0 = cornerOf(f0, a);
            int ha = tri[3 * f0 + k0], hb = tri[3 * f0 + (k0 + 1) % 3], opp = tri[3 * f0 + (k0 + 2) % 3];
            if (hb != c) {
                ha = c;
                hb = a;
                opp = tri[3 * f0 + (cornerOf(f0, c) + 2) % 3];
            }
            pairs[4 * nb] = ha;
            pairs[4 * nb + 1] = hb;
            pairs[4 * nb + 2] = opp;
            pairs[4 * nb + 3] = oppositeOf(f1, a, c);
            pairTris[2 * nb] = f0;
            pairTris[2 * nb + 1] = f1;
            nb++;
        }
        bendPairs = Arrays.copyOf(pairs, nb * 4);
        bendTris = Arrays.copyOf(pairTris, nb * 2);
        vertexTriStart = topology.vertexTriStart;
        vertexTris = topology.vertexTris;
        vertexArea = new float[vertexCount];
        invTriWeight = new float[vertexCount];
        double[] areaSum = new double[vertexCount];
        for (int f = 0; f < nf; f++) {
            for (int k = 0; k < 3; k++) areaSum[tri[3 * f + k]] += restArea[f];
        }
        for (int v = 0; v < vertexCount; v++) {
            vertexArea[v] = (float) (areaSum[v] / 3);
            invTriWeight[v] = areaSum[v] > 0 ? (float) (1 / areaSum[v]) : 0f;
        }
        int[] bendCount = new int[vertexCount];
        for (int i : bendPairs) bendCount[i]++;
        invBendCount = new float[vertexCount];
        for (int v = 0; v < vertexCount; v++) invBendCount[v] = bendCount[v] > 0 ? 1f / bendCount[v] : 0f;
    }

    private static int[] filled(int n, int value) {
        int[] a = new int[n];
        Arrays.fill(a, value);
        return a;
    }

    private void restFrame(int f) {
        int o = 6 * f;
        double u0 = restUv[o], v0 = restUv[o + 1], u1 = restUv[o + 2], v1 = restUv[o + 3], u2 = restUv[o + 4], v2 = restUv[o + 5];
        double cu = (u0 + u1 + u2) / 3, cv = (v0 + v1 + v2) / 3;
        restLocal[o] = (float) (u0 - cu);
        restLocal[o + 1] = (float) (v0 - cv);
        restLocal[o + 2] = (float) (u1 - cu);
        restLocal[o + 3] = (float) (v1 - cv);
        restLocal[o + 4] = (float) (u2 - cu);
        restLocal[o + 5] = (float) (v2 - cv);
        double a = u1 - u0, b = u2 - u0, c = v1 - v0, d = v2 - v0;
        double det = a * d - b * c;
        if (!(det > 0)) {
            throw new IllegalArgumentException("rest triangle " + f + " is degenerate or clockwise (2*area " + det + ")");
        }
        restArea[f] = (float) (0.5 * det);
        System.arraycopy(restLocal, o + 2, restShape, 5 * f, 4);
        restShape[5 * f + 4] = restArea[f];
        restInv[4 * f] = (float) (d / det);
        restInv[4 * f + 1] = (float) (-b / det);
        restInv[4 * f + 2] = (float) (-c / det);
        restInv[4 * f + 3] = (float) (a / det);
    }

    /** @return the corner (0..2) of triangle f at vertex v, or -1 */
    public int cornerOf(int f, int v) {
        for (int k = 0; k < 3; k++) if (tri[3 * f + k] == v) return k;
        return -1;
    }

    private int oppositeOf(int f, int a, int c) {
        for (int k = 0; k < 3; k++) {
            int v = tri[3 * f + k];
            if (v != a && v != c) return v;
        }
        throw new IllegalStateException("triangle " + f + " has no third vertex");
    }

    private boolean sameRest(int f0, int f1, int v) {
        int k0 = cornerOf(f0, v), k1 = cornerOf(f1, v);
        return restUv[6 * f0 + 2 * k0] == restUv[6 * f1 + 2 * k1] && restUv[6 * f0 + 2 * k0 + 1] == restUv[6 * f1 + 2 * k1 + 1];
    }

    private double restDistance(int f, int a, int c) {
        int ka = cornerOf(f, a), kc = cornerOf(f, c);
        double du = restUv[6 * f + 2 * ka] - restUv[6 * f + 2 * kc], dv = restUv[6 * f + 2 * ka + 1] - restUv[6 * f + 2 * kc + 1];
        return Math.sqrt(du * du + dv * dv);
    }

    /** @return #F */
    public int triangleCount() {
        return tri.length / 3;
    }

    /** @return #E */
    public int edgeCount() {
        return edges.length / 2;
    }

    /** @return #B, the number of bending pairs (interior edges) */
    public int bendPairCount() {
        return bendPairs.length / 4;
    }

    /** @return the summed rest area, square metres */
    public double totalRestArea() {
        double s = 0;
        for (float a : restArea) s += a;
        return s;
    }

    /** @return a new builder */
    public static Builder builder() {
        return new Builder();
    }

    /**
     * Builds a {@link ClothModel}. Required: {@link #triangles}, {@link #restCorners}; the vertex count
     * defaults to one more than the largest index.
     */
    public static final class Builder {
        private int[] tri;
        private float[] cornerUv;
        private int vertexCount = -1;
        private int[] level;
        private int[] pendingCorner;

        private Builder() {
        }

        /**
         * @param tri #F*3 vertex indices, counter-clockwise seen from the front side (not copied)
         * @return this
         */
        public Builder triangles(int[] tri) {
            this.tri = tri;
            return this;
        }

        /**
         * @param cornerUv #F*6 rest (u, v) in metres of each triangle corner (not copied); every rest
         *                 triangle must be counter-clockwise with positive area
         * @return this
         */
        public Builder restCorners(float[] cornerUv) {
            this.cornerUv = cornerUv;
            return this;
        }

        /**
         * @param n #V, at least one more than the largest index (vertices on no triangle are allowed)
         * @return this
         */
        public Builder vertexCount(int n) {
            this.vertexCount = n;
            return this;
        }

        /**
         * Refinement bookkeeping carried over by {@link Sqrt3Refiner}.
         *
         * @param level         #F generations, or null for all 0
         * @param pendingCorner #F centroid corners of unflipped split triangles (-1 for none), or null
         * @return this
         */
        public Builder refinement(int[] level, int[] pendingCorner) {
            this.level = level;
            this.pendingCorner = pendingCorner;
            return this;
        }

        /**
         * @return the model
         * @throws IllegalArgumentException when shapes, indices or rest triangles are invalid
         */
        public ClothModel build() {
            if (tri == null || cornerUv == null) throw new IllegalArgumentException("triangles and rest corners are required");
            if (tri.length % 3 != 0) throw new IllegalArgumentException("tri length " + tri.length + " is not a multiple of 3");
            if (cornerUv.length != tri.length * 2) throw new IllegalArgumentException("cornerUv length " + cornerUv.length + " is not 2*tri length");
            int nf = tri.length / 3;
            if (level != null && level.length != nf) throw new IllegalArgumentException("level length is not #F");
            if (pendingCorner != null && pendingCorner.length != nf) throw new IllegalArgumentException("pendingCorner length is not #F");
            int max = -1;
            for (int i = 0; i < tri.length; i++) {
                if (tri[i] < 0) throw new IllegalArgumentException("tri[" + i + "] is negative");
                max = Math.max(max, tri[i]);
            }
            if (vertexCount < 0) vertexCount = max + 1;
            if (max >= vertexCount) throw new IllegalArgumentException("index " + max + " out of range for " + vertexCount + " vertices");
            for (int f = 0; f < nf; f++) {
                int a = tri[3 * f], b = tri[3 * f + 1], c = tri[3 * f + 2];
                if (a == b || b == c || a == c) throw new IllegalArgumentException("triangle " + f + " repeats a vertex");
            }
            for (int i = 0; i < cornerUv.length; i++) {
                if (!Float.isFinite(cornerUv[i])) throw new IllegalArgumentException("cornerUv[" + i + "] is not finite");
            }
            return new ClothModel(this);
        }
    }
}
