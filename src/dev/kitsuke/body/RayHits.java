package dev.kitsuke.body;

import java.util.Arrays;

/**
 * A growable list of ray hits, sorted by the ray parameter t once a ray cast has filled it.
 * Reused between casts; it only allocates when it grows.
 */
public final class RayHits {
    private float[] t = new float[16];
    private int[] tri = new int[16];
    private float[] p = new float[48];
    private boolean[] entering = new boolean[16];
    private int count;

    /** @return the number of hits */
    public int count() {
        return count;
    }

    /**
     * @param i hit index, 0 (nearest) to count-1 (farthest)
     * @return the ray parameter: the hit is at o + t d
     */
    public float t(int i) {
        return t[check(i)];
    }

    /**
     * @param i hit index
     * @return the body triangle hit
     */
    public int tri(int i) {
        return tri[check(i)];
    }

    /**
     * @param i hit index
     * @return x of the hit point, metres
     */
    public float x(int i) {
        return p[3 * check(i)];
    }

    /**
     * @param i hit index
     * @return y of the hit point, metres
     */
    public float y(int i) {
        return p[3 * check(i) + 1];
    }

    /**
     * @param i hit index
     * @return z of the hit point, metres
     */
    public float z(int i) {
        return p[3 * check(i) + 2];
    }

    /**
     * @param i hit index
     * @return whether the ray enters the body there (it meets the triangle's front side)
     */
    public boolean entering(int i) {
        return entering[check(i)];
    }

    /** Removes all hits. */
    public void clear() {
        count = 0;
    }

    private int check(int i) {
        if (i < 0 || i >= count) throw new IndexOutOfBoundsException("hit " + i + " of " + count);
        return i;
    }

    void add(float ht, int htri, float x, float y, float z, boolean in) {
        if (count == t.length) {
            int n = count * 2;
            t = Arrays.copyOf(t, n);
            tri = Arrays.copyOf(tri, n);
            p = Arrays.copyOf(p, 3 * n);
            entering = Arrays.copyOf(entering, n);
        }
        t[count] = ht;
        tri[count] = htri;
        p[3 * count] = x;
        p[3 * count + 1] = y;
        p[3 * count + 2] = z;
        entering[count] = in;
        count++;
    }

    /**
     * Sorts by t (ties by triangle, for determinism), then drops repeated hits of one crossing: a ray
     * through an edge or vertex meets every triangle there at the same t, in the same direction.
     *
     * @param tolerance t difference under which two hits in the same direction are one crossing
     */
    void sortAndMerge(float tolerance) {
        for (int i = 1; i < count; i++) {
            for (int j = i; j > 0 && before(j, j - 1); j--) swap(j, j - 1);
        }
        int n = 0;
        for (int i = 0; i < count; i++) {
            if (n > 0 && t[i] - t[n - 1] <= tolerance && entering[i] == entering[n - 1]) continue;
            if (n != i) move(i, n);
            n++;
        }
        count = n;
    }

    private boolean before(int a, int b) {
        return t[a] < t[b] || (t[a] == t[b] && tri[a] < tri[b]);
    }

    private void swap(int a, int b) {
        float ft = t[a];
        t[a] = t[b];
        t[b] = ft;
        int it = tri[a];
        tri[a] = tri[b];
        tri[b] = it;
        boolean e = entering[a];
        entering[a] = entering[b];
        entering[b] = e;
        for (int k = 0; k < 3; k++) {
            float f = p[3 * a + k];
            p[3 * a + k] = p[3 * b + k];
            p[3 * b + k] = f;
        }
    }

    private void move(int from, int to) {
        t[to] = t[from];
        tri[to] = tri[from];
        entering[to] = entering[from];
        System.arraycopy(p, 3 * from, p, 3 * to, 3);
    }
}
