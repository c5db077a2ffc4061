package dev.kitsuke.cloth;

/**
 * Element-wise loops over float arrays (lanes), each short enough that the JIT unrolls and vectorizes it
 * (SIMD): a loop with more than about seven array streams is left scalar, so a longer formula is split
 * into several of these. Each element is computed exactly as the scalar expression would be, so the
 * results are bit-identical to a per-element loop. Elements 0..n-1; no allocation.
 */
final class Lanes {
    private Lanes() {
    }

    /** dest = a x + b y. */
    static void lin(float[] a, float[] x, float[] b, float[] y, int n, float[] dest) {
        for (int j = 0; j < n; j++) dest[j] = a[j] * x[j] + b[j] * y[j];
    }

    /** dest = a x - b y (a component of a cross product). */
    static void diff(float[] a, float[] x, float[] b, float[] y, int n, float[] dest) {
        for (int j = 0; j < n; j++) dest[j] = a[j] * x[j] - b[j] * y[j];
    }

    /** dest = x x + y y + z z. */
    static void square(float[] x, float[] y, float[] z, int n, float[] dest) {
        for (int j = 0; j < n; j++) dest[j] = x[j] * x[j] + y[j] * y[j] + z[j] * z[j];
    }

    /** dest = ax bx + ay by + az bz. */
    static void dot(float[] ax, float[] ay, float[] az, float[] bx, float[] by, float[] bz, int n, float[] dest) {
        for (int j = 0; j < n; j++) dest[j] = ax[j] * bx[j] + ay[j] * by[j] + az[j] * bz[j];
    }

    /** dest = dest - w e + g. */
    static void subAdd(float[] w, float[] e, float[] g, int n, float[] dest) {
        for (int j = 0; j < n; j++) dest[j] = dest[j] - w[j] * e[j] + g[j];
    }

    /** dest = (a + b) (w k). */
    static void sumTimes(float[] a, float[] b, float[] w, float k, int n, float[] dest) {
        for (int j = 0; j < n; j++) dest[j] = (a[j] + b[j]) * (w[j] * k);
    }

    /** dest = (a + b) (c d). */
    static void sumTimes(float[] a, float[] b, float[] c, float[] d, int n, float[] dest) {
        for (int j = 0; j < n; j++) dest[j] = (a[j] + b[j]) * (c[j] * d[j]);
    }
}
