package dev.kitsuke.reproduce;

import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;

/** Figures of a garment the comparisons use: which vertices a piece has, how far they moved, folds. */
public final class GarmentMeasures {
    /** Two triangles sharing an edge fold over each other when their normals make more than this, degrees. */
    public static final double FOLD_DEGREES = 120;
    private static final double FOLD_COS = Math.cos(Math.toRadians(FOLD_DEGREES));

    private GarmentMeasures() {
    }

    /**
     * @param pattern the pattern
     * @param name    a piece's name
     * @return its index
     * @throws IllegalArgumentException when there is none of that name
     */
    public static int piece(Pattern pattern, String name) {
        for (int i = 0; i < pattern.pieces().size(); i++) {
            if (pattern.pieces().get(i).name().equals(name)) return i;
        }
        throw new IllegalArgumentException("no piece named '" + name + "'");
    }

    /**
     * @param mesh  the meshed pattern
     * @param piece a piece index
     * @return #V whether each vertex belongs to a triangle of the piece
     */
    public static boolean[] pieceVertices(PatternMesh mesh, int piece) {
        boolean[] in = new boolean[mesh.vertexCount()];
        for (int f = mesh.pieceTriangleStart(piece); f < mesh.pieceTriangleStart(piece + 1); f++) {
            for (int k = 0; k < 3; k++) in[mesh.tri()[3 * f + k]] = true;
        }
        return in;
    }

    /**
     * @param before #V*3 positions
     * @param after  #V*3 positions
     * @param v      a vertex
     * @return how far it moved, metres
     */
    public static double displacement(float[] before, float[] after, int v) {
        double dx = after[3 * v] - before[3 * v], dy = after[3 * v + 1] - before[3 * v + 1], dz = after[3 * v + 2] - before[3 * v + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    /**
     * @param before #V*3 positions
     * @param after  #V*3 positions
     * @param which  #V the vertices to average over, or null for all
     * @return their mean displacement, metres (0 when none)
     */
    public static double meanDisplacement(float[] before, float[] after, boolean[] which) {
        double sum = 0;
        int n = 0;
        for (int v = 0; v < before.length / 3; v++) {
            if (which != null && !which[v]) continue;
            sum += displacement(before, after, v);
            n++;
        }
        return n > 0 ? sum / n : 0;
    }

    /**
     * @param before #V*3 positions
     * @param after  #V*3 positions
     * @param which  #V the vertices to average over, or null for all
     * @return their mean displacement along one axis (0 x, 1 y, 2 z), signed, metres
     */
    public static double meanShift(float[] before, float[] after, boolean[] which, int axis) {
        double sum = 0;
        int n = 0;
        for (int v = 0; v < before.length / 3; v++) {
            if (which != null && !which[v]) continue;
            sum += after[3 * v + axis] - before[3 * v + axis];
            n++;
        }
        return n > 0 ? sum / n : 0;
    }

    /**
     * Interior edges whose two triangles fold over each other: normals more than {@value #FOLD_DEGREES}°
     * apart (a flat cloth has 0°; a sheet folded flat onto itself 180°).
     *
     * @param m   the cloth
     * @param pos #V*3 positions
     * @return how many edges are folded over
     */
    public static int foldedEdges(ClothModel m, float[] pos) {
        int folded = 0;
        double[] a = new double[3], b = new double[3];
        for (int e = 0; e < m.edgeCount(); e++) {
            int f = m.edgeTris[2 * e], g = m.edgeTris[2 * e + 1];
            if (f < 0 || g < 0) continue;
            normal(m, pos, f, a);
            normal(m, pos, g, b);
            double la = Math.sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), lb = Math.sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
            if (!(la > 0 && lb > 0)) continue;
            if ((a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (la * lb) < FOLD_COS) folded++;
        }
        return folded;
    }

    private static void normal(ClothModel m, float[] p, int f, double[] dest) {
        int a = 3 * m.tri[3 * f], b = 3 * m.tri[3 * f + 1], c = 3 * m.tri[3 * f + 2];
        double ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
        double vx = p[c] - p[a], vy = p[c + 1] - p[a + 1], vz = p[c + 2] - p[a + 2];
        dest[0] = uy * vz - uz * vy;
        dest[1] = uz * vx - ux * vz;
        dest[2] = ux * vy - uy * vx;
    }

    /**
     * A colour per triangle from a per-vertex value: the mean of its corners on a blue (0), yellow,
     * red (at {@code max} and above) ramp.
     *
     * @param tri   #F*3 triangles
     * @param value #V values
     * @param max   the value drawn red
     * @return #F colours {@code 0xRRGGBB}
     */
    public static int[] heat(int[] tri, double[] value, double max) {
        int[] rgb = new int[tri.length / 3];
        for (int f = 0; f < rgb.length; f++) {
            double t = (value[tri[3 * f]] + value[tri[3 * f + 1]] + value[tri[3 * f + 2]]) / (3 * max);
            rgb[f] = ramp(Math.max(0, Math.min(1, t)));
        }
        return rgb;
    }

    /** Blue at 0, yellow at 0.5, red at 1. */
    private static int ramp(double t) {
        double r, g, b;
        if (t < 0.5) {
            double s = 2 * t;
            r = 0.25 + 0.75 * s;
            g = 0.45 + 0.45 * s;
            b = 0.85 - 0.75 * s;
        } else {
            double s = 2 * t - 1;
            r = 1;
            g = 0.9 - 0.75 * s;
            b = 0.1;
        }
        return ((int) Math.round(255 * r) << 16) | ((int) Math.round(255 * g) << 8) | (int) Math.round(255 * b);
    }

    /**
     * @param before #V*3 positions
     * @param after  #V*3 positions
     * @return #V displacement of each vertex, metres
     */
    public static double[] displacements(float[] before, float[] after) {
        double[] d = new double[before.length / 3];
        for (int v = 0; v < d.length; v++) d[v] = displacement(before, after, v);
        return d;
    }
}
