package dev.kitsuke.body;

import dev.kitsuke.mesh.MeshTopology;
import dev.kitsuke.mesh.TriMesh;

/**
 * A character's surface: the mesh in metres with its topology, normals and a {@link Bvh} for
 * exact nearest-point, ray and inside queries. Immutable; queries are thread-safe and allocate nothing.
 * <p>
 * Any number of shells is allowed (a body with eyes and a mouth cavity inside the head is one outer
 * shell and three inner ones); the inside test is the generalized winding number, which also
 * tolerates small holes.
 */
public final class Body {
    private final TriMesh mesh;
    private final MeshTopology topology;
    private final float[] faceNormals;
    private final double[] faceOffsets;
    private final float[] vertexNormals;
    private final float[] vertexPseudoNormals;
    private final float[] edgePseudoNormals;
    private final int[] shellOfTri;
    private final int shells;
    private final float[] bounds;
    /** #F*9 corners of each triangle, in the mesh's order. */
    final float[] triPos;
    final Bvh bvh;
    private volatile TrackerTables trackerTables;

    /**
     * Builds the BVH, topology and normals.
     *
     * @param meshInMetres the body, metres, outward-facing counter-clockwise triangles
     * @throws IllegalArgumentException when the mesh has no triangle
     */
    public Body(TriMesh meshInMetres) {
        if (meshInMetres.triangleCount() == 0) throw new IllegalArgumentException("a body needs at least one triangle");
        mesh = meshInMetres;
        topology = new MeshTopology(mesh);
        int nf = mesh.triangleCount();
        float[] p = mesh.pos;
        int[] t = mesh.tri;
        triPos = new float[nf * 9];
        for (int f = 0; f < nf; f++) {
            for (int k = 0; k < 3; k++) System.arraycopy(p, 3 * t[3 * f + k], triPos, 9 * f + 3 * k, 3);
        }
        faceNormals = new float[nf * 3];
        vertexPseudoNormals = new float[mesh.vertexCount() * 3];
        double[] vp = new double[mesh.vertexCount() * 3];
        for (int f = 0; f < nf; f++) {
            int o = 9 * f;
            double e1x = triPos[o + 3] - triPos[o], e1y = triPos[o + 4] - triPos[o + 1], e1z = triPos[o + 5] - triPos[o + 2];
            double e2x = triPos[o + 6] - triPos[o], e2y = triPos[o + 7] - triPos[o + 1], e2z = triPos[o + 8] - triPos[o + 2];
            double nx = e1y * e2z - e1z * e2y, ny = e1z * e2x - e1x * e2z, nz = e1x * e2y - e1y * e2x;
            double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
            if (len == 0) continue;
            nx /= len;
            ny /= len;
            nz /= len;
            faceNormals[3 * f] = (float) nx;
            faceNormals[3 * f + 1] = (float) ny;
            faceNormals[3 * f + 2] = (float) nz;
            // angle-weighted vertex pseudo-normals (Baerentzen and Aanaes) give a correct inside/outside sign
            for (int k = 0; k < 3; k++) {
                double angle = cornerAngle(triPos, o, k);
                int v = 3 * t[3 * f + k];
                vp[v] += angle * nx;
                vp[v + 1] += angle * ny;
                vp[v + 2] += angle * nz;
            }
        }
        normalize(vp, vertexPseudoNormals);
        faceOffsets = new double[nf];
        for (int f = 0; f < nf; f++) {
            // the plane through corner 0; the float normal tilts it by nanometres, far below any tolerance here
            faceOffsets[f] = (double) faceNormals[3 * f] * triPos[9 * f] + (double) faceNormals[3 * f + 1] * triPos[9 * f + 1]
                    + (double) faceNormals[3 * f + 2] * triPos[9 * f + 2];
        }
        int ne = topology.edgeCount();
        double[] ep = new double[ne * 3];
        for (int e = 0; e < ne; e++) {
            for (int s = 0; s < 2; s++) {
                int f = topology.edgeTris[2 * e + s];
                if (f < 0) continue;
                for (int k = 0; k < 3; k++) ep[3 * e + k] += faceNormals[3 * f + k];
            }
        }
        edgePseudoNormals = new float[ne * 3];
        normalize(ep, edgePseudoNormals);
        vertexNormals = mesh.vertexNormals(new float[mesh.vertexCount() * 3]);
        shellOfTri = new int[nf];
        shells = topology.triangleComponents(shellOfTri);
        bounds = mesh.bounds(new float[6]);
        bvh = new Bvh(p, t);
    }

    private static double cornerAngle(float[] tp, int o, int k) {
        int a = o + 3 * k, b = o + 3 * ((k + 1) % 3), c = o + 3 * ((k + 2) % 3);
        double ux = tp[b] - tp[a], uy = tp[b + 1] - tp[a + 1], uz = tp[b + 2] - tp[a + 2];
        double vx = tp[c] - tp[a], vy = tp[c + 1] - tp[a + 1], vz = tp[c + 2] - tp[a + 2];
        double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
        return Math.atan2(Math.sqrt(cx * cx + cy * cy + cz * cz), ux * vx + uy * vy + uz * vz);
    }

    private static void normalize(double[] src, float[] dest) {
        for (int i = 0; i < src.length; i += 3) {
            double len = Math.sqrt(src[i] * src[i] + src[i + 1] * src[i + 1] + src[i + 2] * src[i + 2]);
            if (len == 0) continue;
            dest[i] = (float) (src[i] / len);
            dest[i + 1] = (float) (src[i + 1] / len);
            dest[i + 2] = (float) (src[i + 2] / len);
        }
    }

    /** @return the mesh, metres (shared: do not modify) */
    public TriMesh mesh() {
        return mesh;
    }

    /** @return the mesh's topology */
    public MeshTopology topology() {
        return topology;
    }

    /** @return #F*3 unit face normals (zero for a degenerate triangle); shared, do not modify */
    public float[] faceNormals() {
        return faceNormals;
    }

    /** @return #F plane offsets: triangle f lies in the plane n(f) . x = offsets[f] */
    double[] faceOffsets() {
        return faceOffsets;
    }

    /** @return #V*3 unit area-weighted vertex normals (for shading); shared, do not modify */
    public float[] vertexNormals() {
        return vertexNormals;
    }

    /** @return the number of connected components (shells) of the surface */
    public int shellCount() {
        return shells;
    }

    /**
     * @param f a triangle
     * @return the shell (connected component) it belongs to, numbered from 0 in order of first triangle
     */
    public int shellOf(int f) {
        return shellOfTri[f];
    }

    /**
     * Axis-aligned bounds.
     *
     * @param dest 6 floats: min xyz, max xyz
     * @return dest
     */
    public float[] bounds(float[] dest) {
        System.arraycopy(bounds, 0, dest, 0, 6);
        return dest;
    }

    /**
     * The exact nearest surface point to (x, y, z), through the BVH.
     *
     * @param x    query point
     * @param y    query point
     * @param z    query point
     * @param dest receives the point
     * @return dest
     */
    public SurfacePoint nearest(float x, float y, float z, SurfacePoint dest) {
        dest.bestD2 = Double.POSITIVE_INFINITY;
        dest.tri = -1;
        bvh.nearest(0, x, y, z, dest);
        return finish(x, y, z, dest);
    }

    /**
     * The exact nearest point, starting from the candidate already in dest ({@code tri}, {@code bu},
     * {@code bv}, {@code feature}, {@code bestD2}), which prunes the search at once when it is good.
     */
    SurfacePoint nearestFrom(float x, float y, float z, SurfacePoint dest) {
        if (bvh.boxDistance2(0, x, y, z) < dest.bestD2) bvh.nearest(0, x, y, z, dest);
        return finish(x, y, z, dest);
    }

    /**
     * Squared distance from p to triangle f; writes the scratch barycentrics and feature into s.
     */
    double closestOn(int f, double px, double py, double pz, SurfacePoint s) {
        return Triangles.closest(triPos, 9 * f, px, py, pz, s);
    }

    /** Fills the public fields of s from its best candidate. */
    SurfacePoint finish(float x, float y, float z, SurfacePoint s) {
        int f = s.tri, o = 9 * f;
        double bu = s.bu, bv = s.bv;
        double ax = triPos[o], ay = triPos[o + 1], az = triPos[o + 2];
        s.x = (float) (ax + (triPos[o + 3] - ax) * bu + (triPos[o + 6] - ax) * bv);
        s.y = (float) (ay + (triPos[o + 4] - ay) * bu + (triPos[o + 7] - ay) * bv);
        s.z = (float) (az + (triPos[o + 5] - az) * bu + (triPos[o + 8] - az) * bv);
        s.u = (float) (1 - bu - bv);
        s.v = (float) bu;
        s.w = (float) bv;
        s.distance = (float) Math.sqrt(s.bestD2);
        float[] n;
        int i;
        if (s.feature == Triangles.FACE) {
            n = faceNormals;
            i = 3 * f;
        } else if (s.feature < Triangles.EDGE) {
            n = vertexPseudoNormals;
            i = 3 * mesh.tri[3 * f + s.feature - Triangles.VERTEX];
        } else {
            n = edgePseudoNormals;
            i = 3 * topology.triEdges[3 * f + s.feature - Triangles.EDGE];
        }
        s.nx = n[i];
        s.ny = n[i + 1];
        s.nz = n[i + 2];
        return s;
    }

    /**
     * All hits of the ray o + t d (t &gt;= 0), sorted by t. A ray through an edge or vertex counts once.
     *
     * @param ox   origin
     * @param oy   origin
     * @param oz   origin
     * @param dx   direction (any non-zero length; t is in units of it)
     * @param dy   direction
     * @param dz   direction
     * @param dest cleared, then receives the hits
     * @return the number of hits
     */
    public int raycast(float ox, float oy, float oz, float dx, float dy, float dz, RayHits dest) {
        dest.clear();
        double len = Math.sqrt((double) dx * dx + (double) dy * dy + (double) dz * dz);
        if (!(len > 0)) return 0;
        bvh.raycast(0, ox, oy, oz, dx, dy, dz, 1.0 / dx, 1.0 / dy, 1.0 / dz, dest);
        // hits closer than a micrometre in the same direction are one crossing of an edge or vertex
        dest.sortAndMerge((float) (1e-6 / len));
        return dest.count();
    }

    /**
     * The generalized winding number at p (Jacobson et al. 2013), evaluated hierarchically (exact
     * near p, dipoles far away): about 1 inside a closed outward-facing shell, 0 outside, and it
     * degrades gracefully at small holes.
     *
     * @param x point
     * @param y point
     * @param z point
     * @return the winding number
     */
    public double windingNumber(float x, float y, float z) {
        return bvh.winding(0, x, y, z);
    }

    /**
     * Robust inside test: the winding number exceeds one half. Inner shells (eyes in a head) stay inside.
     *
     * @param x point
     * @param y point
     * @param z point
     * @return whether the point is inside the body
     */
    public boolean inside(float x, float y, float z) {
        return windingNumber(x, y, z) > 0.5;
    }

    /**
     * Whether the segment from a to b meets a body triangle.
     *
     * @param ax start
     * @param ay start
     * @param az start
     * @param bx end
     * @param by end
     * @param bz end
     * @return true when it crosses or touches the surface
     */
    public boolean segmentCrosses(float ax, float ay, float az, float bx, float by, float bz) {
        double dx = (double) bx - ax, dy = (double) by - ay, dz = (double) bz - az;
        return bvh.segmentHits(0, ax, ay, az, dx, dy, dz, 1 / dx, 1 / dy, 1 / dz);
    }

    /**
     * The packed per-triangle tables of {@link SurfaceTracker} (see {@link TrackerTables}), with the
     * clearance radii; computed on first use, once per body.
     *
     * @return the tables
     */
    TrackerTables trackerTables() {
        TrackerTables t = trackerTables;
        if (t == null) {
            synchronized (this) {
                t = trackerTables;
                if (t == null) trackerTables = t = new TrackerTables(this, MedialBalls.radii(this, vertexPseudoNormals));
            }
        }
        return t;
    }

}
