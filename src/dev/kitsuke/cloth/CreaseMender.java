package dev.kitsuke.cloth;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.SurfacePoint;

/**
 * Mends what the relaxation leaves in the body's creases (an armpit: arm on one side, torso on the
 * other), found by the exact tests of {@link ClothQuality}: triangles facing the body and edges through
 * it. The solver sees the tracked body points at the corners only, and in a crease they can disagree
 * with the nearest point to a triangle's centroid or an edge's middle, so a small fold or a short cut
 * across the crease stays. Each round turns every triangle facing the body rigidly about its centroid
 * until its front faces the body normal there, and lifts both ends of every edge through the body until
 * its middle lies at the cloth offset outside (corners moved by several take the mean); then relaxes the
 * cloth a few iterations so the neighbours follow. The first round checks the whole cloth, later ones the
 * parts within two rings of what they moved; it stops when two rounds in a row leave no fewer to mend.
 */
public final class CreaseMender {
    /** Rounds at most that Wrap and the end of a drag give the mending. */
    public static final int ROUNDS = 10;
    /** Relaxation iterations after each of those rounds. */
    public static final int ITERATIONS = 3;
    private static final double FLIP_COS = -Math.sin(Math.toRadians(ClothQuality.FLIP_TOLERANCE_DEGREES));

    private CreaseMender() {
    }

    /**
     * @param model      the cloth
     * @param state      its state (relaxed in place)
     * @param body       the body
     * @param relaxer    the cloth's relaxer
     * @param rounds     rounds at most
     * @param iterations relaxation iterations per round
     * @param offset     distance kept from the body, metres
     * @return the triangles facing the body and edges through it that are left
     */
    public static int mend(ClothModel model, ClothState state, Body body, Relaxer relaxer, float offset, int rounds, int iterations) {
        int nv = model.vertexCount, nf = model.triangleCount(), ne = model.edgeCount();
        float[] p = state.pos;
        double[] move = new double[3 * nv];
        int[] count = new int[nv];
        // what is checked: everything first, then only around what was mended (the exact tests are the cost)
        boolean[] watchTri = new boolean[nf], watchEdge = new boolean[ne], near = new boolean[nv];
        java.util.Arrays.fill(watchTri, true);
        java.util.Arrays.fill(watchEdge, true);
        SurfacePoint sp = new SurfacePoint();
        int found = 0, best = Integer.MAX_VALUE, stalled = 0;
        for (int round = 0; round <= rounds; round++) {
            java.util.Arrays.fill(move, 0);
            java.util.Arrays.fill(count, 0);
            found = 0;
            for (int f = 0; f < nf; f++) {
                if (watchTri[f] && turn(model.tri, f, p, body, relaxer.bones(), sp, move, count)) found++;
            }
            for (int e = 0; e < ne; e++) {
                if (watchEdge[e] && lift(model.edges, e, p, body, offset, sp, move, count)) found++;
            }
            if (found < best) {
                best = found;
                stalled = 0;
            } else {
                stalled++;
            }
            // done, or two rounds without fewer to mend: what is left does not give way
            if (found == 0 || round == rounds || stalled >= 2) break;
            // each moved corner to the mean of its triangles' and edges' moves
            for (int v = 0; v < nv; v++) {
                if (count[v] == 0 || state.pinned[v]) continue;
                for (int k = 0; k < 3; k++) p[3 * v + k] += (float) (move[3 * v + k] / count[v]);
            }
            relaxer.relax(state, iterations);
            watchAround(model, count, near, watchTri, watchEdge);
        }
        return found;
    }

    /** Watches the triangles within two rings of the moved vertices (count &gt; 0) and their edges. */
    private static void watchAround(ClothModel model, int[] count, boolean[] near, boolean[] watchTri, boolean[] watchEdge) {
        int[] start = model.vertexTriStart, tris = model.vertexTris, tri = model.tri, te = model.topology.triEdges;
        for (int v = 0; v < near.length; v++) near[v] = count[v] > 0;
        for (int ring = 0; ring < 2; ring++) {
            java.util.Arrays.fill(watchTri, false);
            for (int v = 0; v < near.length; v++) {
                if (!near[v]) continue;
                for (int i = start[v]; i < start[v + 1]; i++) watchTri[tris[i]] = true;
            }
            for (int f = 0; f < watchTri.length; f++) {
                if (watchTri[f]) for (int k = 0; k < 3; k++) near[tri[3 * f + k]] = true;
            }
        }
        java.util.Arrays.fill(watchEdge, false);
        for (int f = 0; f < watchTri.length; f++) {
            if (watchTri[f]) for (int k = 0; k < 3; k++) watchEdge[te[3 * f + k]] = true;
        }
    }

    /**
     * When edge e crosses the body, adds to {@code move} the lift of both ends along the body normal at
     * the nearest point to its middle that puts the middle at the offset outside.
     *
     * @return whether e crosses the body
     */
    private static boolean lift(int[] edges, int e, float[] p, Body body, float offset, SurfacePoint sp, double[] move, int[] count) {
        int a = edges[2 * e], b = edges[2 * e + 1];
        if (!body.segmentCrosses(p[3 * a], p[3 * a + 1], p[3 * a + 2], p[3 * b], p[3 * b + 1], p[3 * b + 2])) return false;
        float mx = (p[3 * a] + p[3 * b]) / 2, my = (p[3 * a + 1] + p[3 * b + 1]) / 2, mz = (p[3 * a + 2] + p[3 * b + 2]) / 2;
        body.nearest(mx, my, mz, sp);
        double depth = offset - ((mx - sp.x) * sp.nx + (my - sp.y) * sp.ny + (mz - sp.z) * sp.nz);
        if (!(depth > 0)) depth = offset;
        for (int v : new int[] {a, b}) {
            move[3 * v] += depth * sp.nx;
            move[3 * v + 1] += depth * sp.ny;
            move[3 * v + 2] += depth * sp.nz;
            count[v]++;
        }
        return true;
    }

    /**
     * When triangle f faces the body, adds to {@code move} the displacement of each corner that turns it
     * about its centroid (the shortest rotation) so that its front points along the body normal.
     *
     * @return whether f faces the body
     */
    private static boolean turn(int[] tri, int f, float[] p, Body body, BoneSet bones, SurfacePoint sp, double[] move, int[] count) {
        int a = tri[3 * f], b = tri[3 * f + 1], c = tri[3 * f + 2];
        double gx = (p[3 * a] + p[3 * b] + p[3 * c]) / 3.0, gy = (p[3 * a + 1] + p[3 * b + 1] + p[3 * c + 1]) / 3.0,
                gz = (p[3 * a + 2] + p[3 * b + 2] + p[3 * c + 2]) / 3.0;
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        double len = Math.sqrt(nx * nx + ny * ny + nz * nz);
        if (!(len > 0)) return false;
        body.nearest((float) gx, (float) gy, (float) gz, sp);
        double dot = (nx * sp.nx + ny * sp.ny + nz * sp.nz) / len;
        if (!(sp.distance < ClothQuality.FLIP_CHECK_DISTANCE && dot < FLIP_COS)) return false;
        // in a gap between body parts, cloth going round its limb right side out faces the other part
        if (ClothQuality.roundItsLimb(bones, (float) gx, (float) gy, (float) gz, sp, nx, ny, nz, len)) return false;
        nx /= len;
        ny /= len;
        nz /= len;
        // rotation taking n to the body normal m: axis n x m (any perpendicular when opposite), angle acos(n.m)
        double mx = sp.nx, my = sp.ny, mz = sp.nz;
        double ax = ny * mz - nz * my, ay = nz * mx - nx * mz, az = nx * my - ny * mx;
        double sin = Math.sqrt(ax * ax + ay * ay + az * az), cos = dot;
        if (sin < 1e-9) {
            // opposite: turn about the first edge's direction
            double ul = Math.sqrt(ux * ux + uy * uy + uz * uz);
            ax = ux / ul;
            ay = uy / ul;
            az = uz / ul;
            sin = 0;
        } else {
            ax /= sin;
            ay /= sin;
            az /= sin;
        }
        int[] corners = {a, b, c};
        for (int v : corners) {
            double rx = p[3 * v] - gx, ry = p[3 * v + 1] - gy, rz = p[3 * v + 2] - gz;
            // Rodrigues: r cos + (a x r) sin + a (a.r)(1 - cos)
            double ad = ax * rx + ay * ry + az * rz;
            double cx = ay * rz - az * ry, cy = az * rx - ax * rz, cz = ax * ry - ay * rx;
            double tx = rx * cos + cx * sin + ax * ad * (1 - cos);
            double ty = ry * cos + cy * sin + ay * ad * (1 - cos);
            double tz = rz * cos + cz * sin + az * ad * (1 - cos);
            move[3 * v] += tx - rx;
            move[3 * v + 1] += ty - ry;
            move[3 * v + 2] += tz - rz;
            count[v]++;
        }
        return true;
    }
}
