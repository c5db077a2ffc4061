package dev.kitsuke.render;

import java.util.Arrays;

/**
 * Marks drawn over the 3D scene: polylines (strokes) and point sets (pins), each with its colour
 * and its width or size in pixels. They lie on surfaces and are pulled slightly toward the camera
 * so that the surface does not hide them. Immutable; build one with {@link #builder()}.
 * <p>
 * Layout: {@code xyz} #N*3 packed points of all parts, {@code rgba} #N colours, and per part its
 * first point, point count, kind, and width/size.
 */
public final class Overlay {
    /** An overlay with nothing in it. */
    public static final Overlay EMPTY = builder().build();

    static final int LINE_STRIP = 0;
    static final int LINE_LOOP = 1;
    static final int POINTS = 2;

    final float[] xyz;
    final int[] rgba;
    final int[] first;
    final int[] count;
    final int[] kind;
    final float[] size;

    private Overlay(Builder b) {
        xyz = Arrays.copyOf(b.xyz, b.n * 3);
        rgba = Arrays.copyOf(b.rgba, b.n);
        first = Arrays.copyOf(b.first, b.parts);
        count = Arrays.copyOf(b.count, b.parts);
        kind = Arrays.copyOf(b.kind, b.parts);
        size = Arrays.copyOf(b.size, b.parts);
    }

    /** @return a builder with nothing in it */
    public static Builder builder() {
        return new Builder();
    }

    /** @return the number of polylines and point sets */
    public int partCount() {
        return first.length;
    }

    /** @return the number of points over all parts */
    public int pointCount() {
        return rgba.length;
    }

    /** Collects polylines and points; not thread-safe. */
    public static final class Builder {
        private float[] xyz = new float[3 * 64];
        private int[] rgba = new int[64];
        private int n;
        private int[] first = new int[8];
        private int[] count = new int[8];
        private int[] kind = new int[8];
        private float[] size = new float[8];
        private int parts;

        private Builder() {
        }

        /**
         * Adds an open polyline.
         *
         * @param points #P*3 packed xyz, world coordinates (metres); at least 2 points
         * @param rgb    {@code 0xRRGGBB}
         * @param width  line width in pixels
         * @return this
         */
        public Builder polyline(float[] points, int rgb, float width) {
            return add(points, rgb, width, LINE_STRIP, 2);
        }

        /**
         * Adds a closed polyline (the last point joins the first).
         *
         * @param points #P*3 packed xyz; at least 3 points
         * @param rgb    {@code 0xRRGGBB}
         * @param width  line width in pixels
         * @return this
         */
        public Builder loop(float[] points, int rgb, float width) {
            return add(points, rgb, width, LINE_LOOP, 3);
        }

        /**
         * Adds round points.
         *
         * @param points #P*3 packed xyz; at least 1 point
         * @param rgb    {@code 0xRRGGBB}
         * @param size   diameter in pixels
         * @return this
         */
        public Builder points(float[] points, int rgb, float size) {
            return add(points, rgb, size, POINTS, 1);
        }

        private Builder add(float[] points, int rgb, float px, int k, int min) {
            int p = points.length / 3;
            if (points.length % 3 != 0 || p < min) {
                throw new IllegalArgumentException("need at least " + min + " xyz points, got " + points.length + " floats");
            }
            for (float f : points) {
                if (!Float.isFinite(f)) throw new IllegalArgumentException("overlay point is not finite");
            }
            if ((n + p) * 3 > xyz.length) {
                int cap = Math.max(2 * xyz.length / 3, n + p);
                xyz = Arrays.copyOf(xyz, cap * 3);
                rgba = Arrays.copyOf(rgba, cap);
            }
            if (parts == first.length) {
                first = Arrays.copyOf(first, parts * 2);
                count = Arrays.copyOf(count, parts * 2);
                kind = Arrays.copyOf(kind, parts * 2);
                size = Arrays.copyOf(size, parts * 2);
            }
            System.arraycopy(points, 0, xyz, 3 * n, points.length);
            Arrays.fill(rgba, n, n + p, 0xFF000000 | rgb);
            first[parts] = n;
            count[parts] = p;
            kind[parts] = k;
            size[parts] = px;
            parts++;
            n += p;
            return this;
        }

        /** @return the overlay */
        public Overlay build() {
            return new Overlay(this);
        }
    }
}
