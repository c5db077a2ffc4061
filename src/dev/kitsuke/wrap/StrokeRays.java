package dev.kitsuke.wrap;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.RayHits;
import java.util.Arrays;

/**
 * Turns a drawing gesture into stroke points: one ray per cursor position (from the camera through
 * the pixel), cast at the body or at a dressed garment. On the body it keeps the first hit of each
 * ray (the front stroke) and the last (the back stroke, for laser mode: one drag draws on the front
 * and the back of the body at once). On the cloth it keeps the nearest hit with its triangle and
 * barycentrics. Points closer than the spacing to the one before are skipped.
 */
public final class StrokeRays {
    private final Body body;
    private final float spacing;
    private final RayHits hits = new RayHits();
    private final ClothPicker.Hit clothHit = new ClothPicker.Hit();
    private final Points front = new Points();
    private final Points back = new Points();
    private int[] clothTri = new int[16];
    private float[] clothBary = new float[32];
    /** Rays that missed after one had hit: the drag left the surface (and maybe came back). */
    private int missed;

    /**
     * @param body    the body to cast at
     * @param spacing smallest distance between two points of a stroke (metres, &gt;= 0)
     */
    public StrokeRays(Body body, float spacing) {
        this.body = body;
        this.spacing = spacing;
    }

    /**
     * Casts a ray at the body: its first hit goes to the front stroke, its last (when the ray hits
     * more than once) to the back stroke.
     *
     * @param ox origin
     * @param oy origin
     * @param oz origin
     * @param dx direction (non-zero)
     * @param dy direction
     * @param dz direction
     * @return the number of hits (0: the ray missed the body)
     */
    public int addBodyRay(float ox, float oy, float oz, float dx, float dy, float dz) {
        int n = body.raycast(ox, oy, oz, dx, dy, dz, hits);
        if (n == 0) {
            if (front.count > 0) missed++;
            return 0;
        }
        front.add(hits.x(0), hits.y(0), hits.z(0), spacing);
        if (n > 1) back.add(hits.x(n - 1), hits.y(n - 1), hits.z(n - 1), spacing);
        return n;
    }

    /**
     * Casts a ray at a cloth: its nearest hit goes to the cloth stroke.
     *
     * @param pos #V*3 the cloth's positions now
     * @param tri #F*3 its triangles
     * @param ox  origin
     * @param oy  origin
     * @param oz  origin
     * @param dx  direction (non-zero)
     * @param dy  direction
     * @param dz  direction
     * @return whether the ray hit the cloth
     */
    public boolean addClothRay(float[] pos, int[] tri, float ox, float oy, float oz, float dx, float dy, float dz) {
        if (!ClothPicker.pick(pos, tri, ox, oy, oz, dx, dy, dz, clothHit)) {
            if (front.count > 0) missed++;
            return false;
        }
        int before = front.count;
        front.add(clothHit.x, clothHit.y, clothHit.z, spacing);
        if (front.count == before) return true;
        int i = front.count - 1;
        if (i >= clothTri.length) {
            clothTri = Arrays.copyOf(clothTri, 2 * clothTri.length);
            clothBary = Arrays.copyOf(clothBary, 2 * clothTri.length);
        }
        clothTri[i] = clothHit.tri;
        clothBary[2 * i] = clothHit.b1;
        clothBary[2 * i + 1] = clothHit.b2;
        return true;
    }

    /** @return how many rays missed the surface after the first hit: the stroke keeps only the parts on it */
    public int missed() {
        return missed;
    }

    /** @return the first hits so far (body) or the cloth hits (cloth): #P*3 */
    public float[] front() {
        return front.toArray();
    }

    /** @return the last hits of the rays that hit the body more than once: #P*3 */
    public float[] back() {
        return back.toArray();
    }

    /** @return the cloth triangle under each cloth point, #P */
    public int[] clothTri() {
        return Arrays.copyOf(clothTri, front.count);
    }

    /** @return the barycentrics (b1, b2) of each cloth point, #P*2 */
    public float[] clothBary() {
        return Arrays.copyOf(clothBary, 2 * front.count);
    }

    /** A growable packed xyz list. */
    private static final class Points {
        private float[] xyz = new float[48];
        private int count;

        void add(float x, float y, float z, float spacing) {
            if (count > 0) {
                float dx = x - xyz[3 * count - 3], dy = y - xyz[3 * count - 2], dz = z - xyz[3 * count - 1];
                if (dx * dx + dy * dy + dz * dz < spacing * spacing) return;
            }
            if (3 * count + 3 > xyz.length) xyz = Arrays.copyOf(xyz, 2 * xyz.length);
            xyz[3 * count] = x;
            xyz[3 * count + 1] = y;
            xyz[3 * count + 2] = z;
            count++;
        }

        float[] toArray() {
            return Arrays.copyOf(xyz, 3 * count);
        }
    }
}
