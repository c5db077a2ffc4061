package dev.kitsuke.body;

import java.util.Arrays;

/**
 * A bounding volume hierarchy over a triangle soup, on flat arrays (no object per node). Built once
 * by median splits along the longest axis of the triangle centroids (sorted keys, so the tree is
 * deterministic), leaves of at most {@value #LEAF} triangles. Queries recurse on the Java stack, so
 * they allocate nothing and any number of threads may run them at once.
 * <ul>
 * <li>{@code box}: #N*6, min xyz then max xyz of each node</li>
 * <li>{@code first}, {@code count}: a leaf holds triangles {@code first .. first+count-1} of the
 *     leaf order; an inner node has {@code count == 0} and children {@code first} and {@code first+1}</li>
 * <li>{@code order}: #F, original index of the triangle at each leaf-order position</li>
 * <li>{@code tv}: #F*9, the corners of each triangle in leaf order</li>
 * <li>{@code dip}: #N*7, area-weighted centroid (3), summed area vector (3) and radius (1) of each
 *     node, for the far-field winding number</li>
 * </ul>
 */
final class Bvh {
    /** Largest number of triangles in a leaf. */
    static final int LEAF = 4;
    /** A node farther than this many radii uses its dipole for the winding number (Barill et al. 2018). */
    static final double FAR = 2.5;
    private static final double FOUR_PI = 4 * Math.PI;

    final int[] order;
    final float[] tv;
    final float[] box;
    final int[] first;
    final int[] count;
    final float[] dip;
    private int nodes;

    /**
     * Builds the hierarchy.
     *
     * @param pos #V*3 packed xyz
     * @param tri #F*3 vertex indices (at least one triangle)
     */
    Bvh(float[] pos, int[] tri) {
        int nf = tri.length / 3;
        order = new int[nf];
        for (int i = 0; i < nf; i++) order[i] = i;
        float[] cen = new float[nf * 3];
        for (int f = 0; f < nf; f++) {
            for (int k = 0; k < 3; k++) {
                cen[3 * f + k] = (pos[3 * tri[3 * f] + k] + pos[3 * tri[3 * f + 1] + k] + pos[3 * tri[3 * f + 2] + k]) / 3f;
            }
        }
        int cap = Math.max(1, 2 * nf);
        float[] bx = new float[cap * 6];
        int[] fi = new int[cap];
        int[] co = new int[cap];
        long[] keys = new long[nf];
        nodes = 1;
        build(0, 0, nf, pos, tri, cen, keys, bx, fi, co);
        box = Arrays.copyOf(bx, nodes * 6);
        first = Arrays.copyOf(fi, nodes);
        count = Arrays.copyOf(co, nodes);
        tv = new float[nf * 9];
        for (int i = 0; i < nf; i++) {
            for (int k = 0; k < 3; k++) System.arraycopy(pos, 3 * tri[3 * order[i] + k], tv, 9 * i + 3 * k, 3);
        }
        dip = new float[nodes * 7];
        dipoles(0);
    }

    private void build(int node, int lo, int hi, float[] pos, int[] tri, float[] cen, long[] keys,
                       float[] bx, int[] fi, int[] co) {
        float[] b = new float[6];
        Arrays.fill(b, 0, 3, Float.POSITIVE_INFINITY);
        Arrays.fill(b, 3, 6, Float.NEGATIVE_INFINITY);
        float[] cb = b.clone();
        for (int i = lo; i < hi; i++) {
            int f = order[i];
            for (int c = 0; c < 3; c++) {
                int v = 3 * tri[3 * f + c];
                for (int k = 0; k < 3; k++) {
                    b[k] = Math.min(b[k], pos[v + k]);
                    b[3 + k] = Math.max(b[3 + k], pos[v + k]);
                }
            }
            for (int k = 0; k < 3; k++) {
                cb[k] = Math.min(cb[k], cen[3 * f + k]);
                cb[3 + k] = Math.max(cb[3 + k], cen[3 * f + k]);
            }
        }
        System.arraycopy(b, 0, bx, 6 * node, 6);
        int axis = 0;
        for (int k = 1; k < 3; k++) if (cb[3 + k] - cb[k] > cb[3 + axis] - cb[axis]) axis = k;
        if (hi - lo <= LEAF || !(cb[3 + axis] > cb[axis])) {
            fi[node] = lo;
            co[node] = hi - lo;
            return;
        }
        // sort by centroid along the axis: sortable float bits in the high word, position in the low
        for (int i = lo; i < hi; i++) {
            int bits = Float.floatToIntBits(cen[3 * order[i] + axis]);
            bits ^= (bits >> 31) & 0x7fffffff;
            keys[i] = ((long) bits << 32) | (order[i] & 0xffffffffL);
        }
        Arrays.sort(keys, lo, hi);
        for (int i = lo; i < hi; i++) order[i] = (int) keys[i];
        int mid = (lo + hi) >>> 1;
        int left = nodes;
        nodes += 2;
        fi[node] = left;
        co[node] = 0;
        build(left, lo, mid, pos, tri, cen, keys, bx, fi, co);
        build(left + 1, mid, hi, pos, tri, cen, keys, bx, fi, co);
    }

    /** Fills {@code dip} bottom-up: area vector, area-weighted centroid, radius over the box corners. */
    private double dipoles(int node) {
        int d = 7 * node;
        double area, cx, cy, cz, ax, ay, az;
        if (count[node] > 0) {
            area = 0;
            cx = cy = cz = ax = ay = az = 0;
            for (int i = first[node]; i < first[node] + count[node]; i++) {
                int o = 9 * i;
                double e1x = tv[o + 3] - tv[o], e1y = tv[o + 4] - tv[o + 1], e1z = tv[o + 5] - tv[o + 2];
                double e2x = tv[o + 6] - tv[o], e2y = tv[o + 7] - tv[o + 1], e2z = tv[o + 8] - tv[o + 2];
                double nx = 0.5 * (e1y * e2z - e1z * e2y), ny = 0.5 * (e1z * e2x - e1x * e2z), nz = 0.5 * (e1x * e2y - e1y * e2x);
                double a = Math.sqrt(nx * nx + ny * ny + nz * nz);
                ax += nx;
                ay += ny;
                az += nz;
                area += a;
                cx += a * (tv[o] + tv[o + 3] + tv[o + 6]) / 3;
                cy += a * (tv[o + 1] + tv[o + 4] + tv[o + 7]) / 3;
                cz += a * (tv[o + 2] + tv[o + 5] + tv[o + 8]) / 3;
            }
        } else {
            int l = first[node], r = l + 1;
            double al = dipoles(l), ar = dipoles(r);
            area = al + ar;
            int dl = 7 * l, dr = 7 * r;
            cx = al * dip[dl] + ar * dip[dr];
            cy = al * dip[dl + 1] + ar * dip[dr + 1];
            cz = al * dip[dl + 2] + ar * dip[dr + 2];
            ax = dip[dl + 3] + dip[dr + 3];
            ay = dip[dl + 4] + dip[dr + 4];
            az = dip[dl + 5] + dip[dr + 5];
        }
        int b = 6 * node;
        if (area > 0) {
            cx /= area;
            cy /= area;
            cz /= area;
        } else {
            cx = 0.5 * (box[b] + box[b + 3]);
            cy = 0.5 * (box[b + 1] + box[b + 4]);
            cz = 0.5 * (box[b + 2] + box[b + 5]);
        }
        double rx = Math.max(cx - box[b], box[b + 3] - cx), ry = Math.max(cy - box[b + 1], box[b + 4] - cy),
                rz = Math.max(cz - box[b + 2], box[b + 5] - cz);
        dip[d] = (float) cx;
        dip[d + 1] = (float) cy;
        dip[d + 2] = (float) cz;
        dip[d + 3] = (float) ax;
        dip[d + 4] = (float) ay;
        dip[d + 5] = (float) az;
        // rounded up so the far-field test stays conservative
        dip[d + 6] = Math.nextUp((float) Math.sqrt(rx * rx + ry * ry + rz * rz));
        return area;
    }

    /** Squared distance from p to a node's box (0 inside). */
    double boxDistance2(int node, double px, double py, double pz) {
        int b = 6 * node;
        double dx = Math.max(0, Math.max(box[b] - px, px - box[b + 3]));
        double dy = Math.max(0, Math.max(box[b + 1] - py, py - box[b + 4]));
        double dz = Math.max(0, Math.max(box[b + 2] - pz, pz - box[b + 5]));
        return dx * dx + dy * dy + dz * dz;
    }

    /**
     * Nearest triangle to p, improving on the candidate already in s ({@code s.bestD2}, {@code s.tri},
     * {@code s.bu}, {@code s.bv}, {@code s.feature}); only strictly nearer candidates replace it.
     */
    void nearest(int node, double px, double py, double pz, SurfacePoint s) {
        nearestAwayFrom(node, px, py, pz, null, -1, s);
    }

    /**
     * As {@link #nearest}, but skipping the triangles on vertex {@code skip} ({@code tri}: the
     * mesh's #F*3 corner indices): the nearest surface away from that vertex's own fan. With
     * {@code skip} -1 nothing is skipped and {@code tri} is not read.
     */
    void nearestAwayFrom(int node, double px, double py, double pz, int[] tri, int skip, SurfacePoint s) {
        if (count[node] > 0) {
            for (int i = first[node], end = i + count[node]; i < end; i++) {
                int f = 3 * order[i];
                if (skip >= 0 && (tri[f] == skip || tri[f + 1] == skip || tri[f + 2] == skip)) continue;
                double d2 = Triangles.closest(tv, 9 * i, px, py, pz, s);
                if (d2 < s.bestD2) {
                    s.bestD2 = d2;
                    s.tri = order[i];
                    s.bu = s.su;
                    s.bv = s.sv;
                    s.feature = s.sfeature;
                }
            }
            return;
        }
        int l = first[node], r = l + 1;
        double dl = boxDistance2(l, px, py, pz), dr = boxDistance2(r, px, py, pz);
        // the nearer child first, so the bound shrinks early and the other is often pruned
        if (dr < dl) {
            int t = l;
            l = r;
            r = t;
            double td = dl;
            dl = dr;
            dr = td;
        }
        if (dl < s.bestD2) nearestAwayFrom(l, px, py, pz, tri, skip, s);
        if (dr < s.bestD2) nearestAwayFrom(r, px, py, pz, tri, skip, s);
    }

    /** Whether the ray o + t d, t in [t0, t1], meets a node's box (slab test; inv = 1/d). */
    private boolean rayBox(int node, double ox, double oy, double oz, double ix, double iy, double iz, double t0, double t1) {
        int b = 6 * node;
        double lo = t0, hi = t1;
        double a = (box[b] - ox) * ix, c = (box[b + 3] - ox) * ix;
        lo = Math.max(lo, Math.min(a, c));
        hi = Math.min(hi, Math.max(a, c));
        a = (box[b + 1] - oy) * iy;
        c = (box[b + 4] - oy) * iy;
        lo = Math.max(lo, Math.min(a, c));
        hi = Math.min(hi, Math.max(a, c));
        a = (box[b + 2] - oz) * iz;
        c = (box[b + 5] - oz) * iz;
        lo = Math.max(lo, Math.min(a, c));
        hi = Math.min(hi, Math.max(a, c));
        // NaN (0 * inf on a box face) compares false: treat the box as hit, the triangle test decides
        return !(lo > hi * (1 + 1e-12) + 1e-12);
    }

    /** Collects every hit with t &gt;= 0 of the ray o + t d into hits (unsorted). */
    void raycast(int node, double ox, double oy, double oz, double dx, double dy, double dz,
                 double ix, double iy, double iz, RayHits hits) {
        if (!rayBox(node, ox, oy, oz, ix, iy, iz, 0, Double.POSITIVE_INFINITY)) return;
        if (count[node] > 0) {
            for (int i = first[node], end = i + count[node]; i < end; i++) {
                double t = Triangles.intersect(tv, 9 * i, ox, oy, oz, dx, dy, dz);
                if (t >= 0) {
                    hits.add((float) t, order[i], (float) (ox + t * dx), (float) (oy + t * dy), (float) (oz + t * dz),
                            Triangles.entering(tv, 9 * i, dx, dy, dz));
                }
            }
            return;
        }
        raycast(first[node], ox, oy, oz, dx, dy, dz, ix, iy, iz, hits);
        raycast(first[node] + 1, ox, oy, oz, dx, dy, dz, ix, iy, iz, hits);
    }

    /** Whether the segment o + t d, t in [0, 1], meets any triangle. */
    boolean segmentHits(int node, double ox, double oy, double oz, double dx, double dy, double dz,
                        double ix, double iy, double iz) {
        if (!rayBox(node, ox, oy, oz, ix, iy, iz, 0, 1)) return false;
        if (count[node] > 0) {
            for (int i = first[node], end = i + count[node]; i < end; i++) {
                double t = Triangles.intersect(tv, 9 * i, ox, oy, oz, dx, dy, dz);
                if (t >= 0 && t <= 1) return true;
            }
            return false;
        }
        return segmentHits(first[node], ox, oy, oz, dx, dy, dz, ix, iy, iz)
                || segmentHits(first[node] + 1, ox, oy, oz, dx, dy, dz, ix, iy, iz);
    }

    /** Generalized winding number at p: exact near p, the nodes' dipoles far from it. */
    double winding(int node, double px, double py, double pz) {
        int d = 7 * node;
        double rx = dip[d] - px, ry = dip[d + 1] - py, rz = dip[d + 2] - pz;
        double r2 = rx * rx + ry * ry + rz * rz, far = FAR * dip[d + 6];
        if (r2 > far * far) {
            return (dip[d + 3] * rx + dip[d + 4] * ry + dip[d + 5] * rz) / (FOUR_PI * r2 * Math.sqrt(r2));
        }
        if (count[node] > 0) {
            double w = 0;
            for (int i = first[node], end = i + count[node]; i < end; i++) w += Triangles.solidAngle(tv, 9 * i, px, py, pz);
            return w / FOUR_PI;
        }
        return winding(first[node], px, py, pz) + winding(first[node] + 1, px, py, pz);
    }
}
