package dev.kitsuke.body;

import java.util.ArrayList;
import java.util.List;

/**
 * Cuts one shell of a body with a plane and returns its cross-sections: the connected pieces of the
 * cut (each closed loop, or open chain at a hole), with centroid, size and bounds. Used to find limbs.
 */
final class Slicer {
    /** One connected piece of a cut. */
    static final class Section {
        /** Centroid of the cut curve (weighted by length), metres. */
        final double cx;
        /** See {@link #cx}. */
        final double cy;
        /** See {@link #cx}. */
        final double cz;
        /** Length of the cut curve, metres. */
        final double perimeter;
        /** Bounds of the cut curve: min xyz, max xyz. */
        final double[] bounds;

        Section(double cx, double cy, double cz, double perimeter, double[] bounds) {
            this.cx = cx;
            this.cy = cy;
            this.cz = cz;
            this.perimeter = perimeter;
            this.bounds = bounds;
        }

        /** @return whether the section spans the plane x = 0 */
        boolean spansMidline() {
            return bounds[0] < 0 && bounds[3] > 0;
        }

        @Override
        public String toString() {
            return String.format(java.util.Locale.ROOT, "Section[(%.3f, %.3f, %.3f), perimeter %.3f, x %.3f..%.3f]",
                    cx, cy, cz, perimeter, bounds[0], bounds[3]);
        }
    }

    private Slicer() {
    }

    /**
     * @param body  the body
     * @param shell the shell to cut
     * @param ox    a point of the plane
     * @param oy    a point of the plane
     * @param oz    a point of the plane
     * @param nx    the plane's normal (any length)
     * @param ny    the plane's normal
     * @param nz    the plane's normal
     * @return the sections, in order of their first crossed edge (deterministic)
     */
    static List<Section> slice(Body body, int shell, double ox, double oy, double oz, double nx, double ny, double nz) {
        float[] p = body.mesh().pos;
        int[] tri = body.mesh().tri;
        int[] edges = body.topology().edges;
        int[] triEdges = body.topology().triEdges;
        int ne = body.topology().edgeCount();
        int nf = body.mesh().triangleCount();
        // signed side of every vertex; a vertex on the plane counts as above it
        int[] parent = new int[ne];
        for (int e = 0; e < ne; e++) parent[e] = -1;
        double[] sx = new double[ne], sy = new double[ne], sz = new double[ne];
        for (int e = 0; e < ne; e++) {
            int a = 3 * edges[2 * e], b = 3 * edges[2 * e + 1];
            double da = (p[a] - ox) * nx + (p[a + 1] - oy) * ny + (p[a + 2] - oz) * nz;
            double db = (p[b] - ox) * nx + (p[b + 1] - oy) * ny + (p[b + 2] - oz) * nz;
            if ((da >= 0) == (db >= 0)) continue;
            double t = da / (da - db);
            sx[e] = p[a] + t * (p[b] - p[a]);
            sy[e] = p[a + 1] + t * (p[b + 1] - p[a + 1]);
            sz[e] = p[a + 2] + t * (p[b + 2] - p[a + 2]);
            parent[e] = e;
        }
        double[] len = new double[ne];
        for (int f = 0; f < nf; f++) {
            if (body.shellOf(f) != shell) continue;
            int e0 = -1, e1 = -1;
            for (int k = 0; k < 3; k++) {
                int e = triEdges[3 * f + k];
                if (parent[e] < 0) continue;
                if (e0 < 0) e0 = e;
                else e1 = e;
            }
            if (e1 < 0) continue;
            int r0 = find(parent, e0), r1 = find(parent, e1);
            double l = Math.sqrt(sq(sx[e0] - sx[e1]) + sq(sy[e0] - sy[e1]) + sq(sz[e0] - sz[e1]));
            // the segment's length is shared out to its ends' representative below
            len[e0] += 0.5 * l;
            len[e1] += 0.5 * l;
            if (r0 != r1) parent[Math.max(r0, r1)] = Math.min(r0, r1);
        }
        List<Section> out = new ArrayList<>();
        double[] acc = new double[ne * 4];
        double[][] bounds = new double[ne][];
        for (int e = 0; e < ne; e++) {
            if (parent[e] < 0 || len[e] == 0) continue;
            int r = find(parent, e);
            if (bounds[r] == null) {
                bounds[r] = new double[] {Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY,
                        Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY, Double.NEGATIVE_INFINITY};
            }
            acc[4 * r] += len[e] * sx[e];
            acc[4 * r + 1] += len[e] * sy[e];
            acc[4 * r + 2] += len[e] * sz[e];
            acc[4 * r + 3] += len[e];
            double[] b = bounds[r];
            b[0] = Math.min(b[0], sx[e]);
            b[1] = Math.min(b[1], sy[e]);
            b[2] = Math.min(b[2], sz[e]);
            b[3] = Math.max(b[3], sx[e]);
            b[4] = Math.max(b[4], sy[e]);
            b[5] = Math.max(b[5], sz[e]);
        }
        for (int r = 0; r < ne; r++) {
            if (bounds[r] == null) continue;
            double w = acc[4 * r + 3];
            out.add(new Section(acc[4 * r] / w, acc[4 * r + 1] / w, acc[4 * r + 2] / w, w, bounds[r]));
        }
        return out;
    }

    private static int find(int[] parent, int e) {
        while (parent[e] != e) {
            parent[e] = parent[parent[e]];
            e = parent[e];
        }
        return e;
    }

    private static double sq(double x) {
        return x * x;
    }
}
