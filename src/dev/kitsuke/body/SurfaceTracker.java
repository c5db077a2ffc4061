package dev.kitsuke.body;

/**
 * Skin-style tracking of each cloth vertex's nearest body point (PAPER.md A3, Fig. 12; Markosian
 * et al., "Skin", 1999). Each vertex remembers its nearest body triangle; each step a walk starts
 * there and moves over adjacent triangles while the distance falls (across the edge, or around the
 * vertex, that holds the current nearest point), which costs a few triangle tests when the cloth
 * moved a little.
 * <p>
 * A walk ends in a local minimum of the distance, which need not be the global one. Two things make
 * it trustworthy. Near the minimum, the discrete surface is bumpy (non-planar quads, creases): a
 * neighbour can be nearer though the walk stopped, so the walk goes on to the neighbours that can be
 * (those rising steeply enough toward the point, by {@link TrackerTables}; at a corner, its fan).
 * Far from it, another part of the body (the other side of a thin limb, a fold, the
 * opposite wall of a concave region) can be nearer: the answer is trusted only when the point lies
 * within {@link #TRUST} of the clearance at the triangle's corners (the radius of the largest ball
 * touching the surface there, on the point's side, that holds nothing but the corner's own fan; see
 * {@link MedialBalls}). Otherwise, and when the walk takes more than {@link #MAX_STEPS} steps (the
 * point jumped), the exact BVH query answers, seeded with the walk's result so it prunes at once.
 * Over the benchmark's motion ({@code bench.TrackerBenchmark}) 99.8% of tracked points equal the
 * exact nearest point within 1e-6 m (the rest lie on a triangle next to the nearest one, less than
 * a millimetre farther from the point), and 0.3% of queries fall back.
 * <p>
 * Stateless between calls: the tracked state lives in the caller's arrays (a cloth state), so
 * snapshots and refinement can copy it. One tracker per thread (it keeps one scratch point).
 * <ul>
 * <li>{@code pos}: #n*3 cloth positions, packed xyz, metres</li>
 * <li>{@code tri}: #n tracked body triangle of each point ({@code -1}: not tracked yet)</li>
 * <li>{@code closest}: #n*3 nearest body point</li>
 * <li>{@code normal}: #n*3 outward pseudo-normal at the nearest point (see {@link SurfacePoint#nx})</li>
 * </ul>
 */
public final class SurfaceTracker {
    /** Walk steps after which the point is taken to have jumped and the BVH answers. */
    public static final int MAX_STEPS = 32;
    /** Fraction of the clearance radius within which a walk's local minimum is trusted. */
    public static final float TRUST = 0.7f;

    private final Body body;
    private final int[] bodyTri;
    private final int[] neighbors;
    private final int[] vertexTriStart;
    private final int[] vertexTris;
    private final float[] table;
    private final int triangleCount;
    /** #F*9 per triangle: corner 0, then the gradients of the barycentrics of corners 1 and 2 (see {@link #closestOn}). */
    private final float[] face;
    private final SurfacePoint s = new SurfacePoint();

    /**
     * @param body the body to track; its clearance radii are computed on the first tracker (once per body)
     */
    public SurfaceTracker(Body body) {
        this.body = body;
        bodyTri = body.mesh().tri;
        neighbors = body.topology().triNeighbors;
        vertexTriStart = body.topology().vertexTriStart;
        vertexTris = body.topology().vertexTris;
        table = body.trackerTables().table;
        triangleCount = body.mesh().triangleCount();
        face = faceFrames(body.mesh().pos, bodyTri, triangleCount);
    }

    /**
     * A tracker of the same body sharing other's tables (a body's worth of memory), with scratch of its own:
     * one per thread.
     *
     * @param other the tracker to share with
     */
    public SurfaceTracker(SurfaceTracker other) {
        body = other.body;
        bodyTri = other.bodyTri;
        neighbors = other.neighbors;
        vertexTriStart = other.vertexTriStart;
        vertexTris = other.vertexTris;
        table = other.table;
        triangleCount = other.triangleCount;
        face = other.face;
    }

    /**
     * For each triangle a, b, c with edges e1 = b - a, e2 = c - a and normal m = e1 x e2: a, then
     * (e2 x m) / |m|^2 and (m x e1) / |m|^2, whose dot products with p - a are the barycentrics of b and c
     * of p's projection onto the plane (NaN for a degenerate triangle, so no projection lies inside it).
     */
    private static float[] faceFrames(float[] pos, int[] tri, int nf) {
        float[] out = new float[9 * nf];
        for (int f = 0; f < nf; f++) {
            int a = 3 * tri[3 * f], b = 3 * tri[3 * f + 1], c = 3 * tri[3 * f + 2];
            double ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
            double vx = pos[c] - pos[a], vy = pos[c + 1] - pos[a + 1], vz = pos[c + 2] - pos[a + 2];
            double mx = uy * vz - uz * vy, my = uz * vx - ux * vz, mz = ux * vy - uy * vx;
            double m2 = mx * mx + my * my + mz * mz, k = m2 > 0 ? 1 / m2 : Double.NaN;
            int o = 9 * f;
            out[o] = pos[a];
            out[o + 1] = pos[a + 1];
            out[o + 2] = pos[a + 2];
            out[o + 3] = (float) ((vy * mz - vz * my) * k);
            out[o + 4] = (float) ((vz * mx - vx * mz) * k);
            out[o + 5] = (float) ((vx * my - vy * mx) * k);
            out[o + 6] = (float) ((my * uz - mz * uy) * k);
            out[o + 7] = (float) ((mz * ux - mx * uz) * k);
            out[o + 8] = (float) ((mx * uy - my * ux) * k);
        }
        return out;
    }

    /**
     * Squared distance from p to triangle t, with the scratch barycentrics and feature in s. Most
     * queries of a walk project inside the triangle: the barycentrics of the projection
     * ({@link #faceFrames}) tell so, and the distance is then the distance to the plane; others take
     * the general test ({@link Body#closestOn}).
     */
    private double closestOn(int t, double px, double py, double pz) {
        float[] fr = face;
        int o = 9 * t;
        double rx = px - fr[o], ry = py - fr[o + 1], rz = pz - fr[o + 2];
        double bu = rx * fr[o + 3] + ry * fr[o + 4] + rz * fr[o + 5];
        double bv = rx * fr[o + 6] + ry * fr[o + 7] + rz * fr[o + 8];
        if (bu > 0 && bv > 0 && bu + bv < 1) {
            int n = TrackerTables.STRIDE * t;
            float[] tb = table;
            double h = rx * tb[n] + ry * tb[n + 1] + rz * tb[n + 2];
            s.su = bu;
            s.sv = bv;
            s.sfeature = Triangles.FACE;
            return h * h;
        }
        return body.closestOn(t, px, py, pz, s);
    }

    /** @return the body tracked */
    public Body body() {
        return body;
    }

    /**
     * Tracks from scratch with the exact BVH query, for points 0..n-1.
     *
     * @param pos     #n*3 positions
     * @param n       number of points
     * @param tri     #n receives the body triangle
     * @param closest #n*3 receives the nearest body point
     * @param normal  #n*3 receives the outward pseudo-normal
     */
    public void init(float[] pos, int n, int[] tri, float[] closest, float[] normal) {
        for (int i = 0; i < n; i++) {
            body.nearest(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], s);
            write(i, tri, closest, normal);
        }
    }

    /**
     * Incremental tracking: walks from {@code tri[i]} to the new nearest point and falls back to the
     * exact BVH query when the walk's answer cannot be trusted. Same arrays as {@link #init}.
     *
     * @param pos     #n*3 positions
     * @param n       number of points
     * @param tri     #n tracked triangles, updated
     * @param closest #n*3 nearest points, updated
     * @param normal  #n*3 pseudo-normals, updated
     * @return the number of BVH fallbacks
     */
    public int update(float[] pos, int n, int[] tri, float[] closest, float[] normal) {
        int fallbacks = 0;
        for (int i = 0; i < n; i++) {
            if (!track(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], tri[i])) fallbacks++;
            write(i, tri, closest, normal);
        }
        return fallbacks;
    }

    /**
     * Tracks one point (for vertices added by refinement: seed {@code tri[i]} with a nearby vertex's
     * triangle, or -1 for an exact query).
     *
     * @param pos     #n*3 positions
     * @param i       the point
     * @param tri     #n tracked triangles
     * @param closest #n*3 nearest points
     * @param normal  #n*3 pseudo-normals
     */
    public void updateOne(float[] pos, int i, int[] tri, float[] closest, float[] normal) {
        track(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], tri[i]);
        write(i, tri, closest, normal);
    }

    /** Leaves the nearest point to p in s; returns false when the BVH had to answer. */
    private boolean track(float px, float py, float pz, int start) {
        if (start < 0 || start >= triangleCount) {
            body.nearest(px, py, pz, s);
            return false;
        }
        if (walk(px, py, pz, start)) {
            body.finish(px, py, pz, s);
            if (trusted(px, py, pz)) return true;
        }
        body.nearestFrom(px, py, pz, s);
        return false;
    }

    /**
     * Greedy descent over adjacent triangles to a local minimum of the distance, and on from there
     * while a neighbour is nearer: at a minimum inside a face, those of the three triangles across its
     * edges that rise steeply enough toward the query to be nearer ({@link TrackerTables}); at a
     * minimum on an edge, the triangle across it and then the same test; at a corner, its whole fan.
     * False when it ran out of steps.
     */
    private boolean walk(double px, double py, double pz, int t) {
        SurfacePoint s = this.s;
        s.bestD2 = closestOn(t, px, py, pz);
        s.tri = t;
        s.bu = s.su;
        s.bv = s.sv;
        s.feature = s.sfeature;
        for (int step = 0; step < MAX_STEPS; step++) {
            int f = s.feature, cur = s.tri, o = 3 * cur;
            if (f == Triangles.FACE) {
                // a minimum inside the face: only a neighbour rising toward the query can be nearer
                if (!acrossEdges(cur, px, py, pz)) return true;
            } else if (f >= Triangles.EDGE) {
                // nearest point on an edge: the triangle across it, then those across the other
                // edges that the slope test admits (there a heuristic: the query is not right above
                // the face, but scanning the whole fans at both ends would cost a third more per
                // point for a tenth of a percent more exact answers)
                int k = f - Triangles.EDGE, g = neighbors[o + k];
                if (g >= 0 && tryTriangle(g, px, py, pz)) continue;
                if (!acrossEdges(cur, px, py, pz)) return true;
            } else {
                // nearest point at a corner: the triangles around that vertex
                if (!scanFan(bodyTri[o + f - Triangles.VERTEX], cur, px, py, pz)) return true;
            }
        }
        return false;
    }

    /**
     * Tries the neighbours across triangle t's edges that can be nearer than its interior nearest
     * point: the one across the edge opposite corner k is skipped when delta &gt;= d m, with delta the
     * point's distance from that edge and m the neighbour's slope toward the query ({@link TrackerTables}).
     * True when one was nearer.
     */
    private boolean acrossEdges(int t, double px, double py, double pz) {
        SurfacePoint s = this.s;
        float[] tb = table;
        int o = TrackerTables.STRIDE * t;
        double h = px * tb[o] + py * tb[o + 1] + pz * tb[o + 2] - tb[o + TrackerTables.OFFSET];
        int side = h >= 0 ? 0 : 1;
        double bu = s.bu, bv = s.bv, d2 = s.bestD2;
        boolean moved = false;
        for (int k = 0; k < 3; k++) {
            int g = neighbors[3 * t + k];
            if (g < 0) continue;
            double lambda = k == 0 ? 1 - bu - bv : k == 1 ? bu : bv;
            double delta = lambda * tb[o + TrackerTables.ALTITUDE + k], m = tb[o + TrackerTables.SLOPE + 2 * k + side];
            // nearer only when delta < d m
            if (delta * delta >= d2 * m * m) continue;
            if (tryTriangle(g, px, py, pz)) moved = true;
        }
        return moved;
    }

    /** Tries every triangle around vertex v but {@code skip}; true when one was nearer. */
    private boolean scanFan(int v, int skip, double px, double py, double pz) {
        boolean moved = false;
        for (int k = vertexTriStart[v], end = vertexTriStart[v + 1]; k < end; k++) {
            int g = vertexTris[k];
            if (g != skip && tryTriangle(g, px, py, pz)) moved = true;
        }
        return moved;
    }

    /** Takes triangle g as the candidate when it is strictly nearer. */
    private boolean tryTriangle(int g, double px, double py, double pz) {
        // the distance to g's plane bounds the distance to g from below: a cheap rejection
        int o = TrackerTables.STRIDE * g;
        double h = px * table[o] + py * table[o + 1] + pz * table[o + 2] - table[o + TrackerTables.OFFSET];
        // less the float plane offset's rounding (half an ulp of 2), so the bound stays below the distance
        h = Math.abs(h) - 2.5e-7;
        if (h > 0 && h * h >= s.bestD2) return false;
        double d2 = closestOn(g, px, py, pz);
        if (!(d2 < s.bestD2)) return false;
        s.bestD2 = d2;
        s.tri = g;
        s.bu = s.su;
        s.bv = s.sv;
        s.feature = s.sfeature;
        return true;
    }

    /** Whether the walk's point lies well within the empty balls at its triangle's corners. */
    private boolean trusted(float px, float py, float pz) {
        return s.distance <= table[TrackerTables.STRIDE * s.tri + TrackerTables.TRUSTED + (s.outside(px, py, pz) ? 0 : 1)];
    }

    private void write(int i, int[] tri, float[] closest, float[] normal) {
        tri[i] = s.tri;
        closest[3 * i] = s.x;
        closest[3 * i + 1] = s.y;
        closest[3 * i + 2] = s.z;
        normal[3 * i] = s.nx;
        normal[3 * i + 1] = s.ny;
        normal[3 * i + 2] = s.nz;
    }
}
