package dev.kitsuke.cloth;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyContacts;
import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.SurfacePoint;

/**
 * Quality figures of a cloth, measured independently of the solver (the body figures come from the exact
 * checks in {@link BodyContacts}, never from the tracker). A value object for metrics files.
 * <ul>
 * <li>nanVertices: vertices with a coordinate that is not finite (their edges and triangles are left out
 *     of the strain figures)</li>
 * <li>flippedTriangles: triangles within {@link #FLIP_CHECK_DISTANCE} of the body whose front normal
 *     points into the body, i.e. makes more than 90° + {@link #FLIP_TOLERANCE_DEGREES} with the body's
 *     outward normal at the exact nearest body point to their centroid (a triangle standing on edge in
 *     the crest of a wrinkle is not inside out); 0 without a body: in free space a lone triangle has no
 *     inside. Where the cloth lies in a gap between two body parts (a sleeve's underside beside the
 *     trunk) the nearest body point can belong to the other part than the one the cloth goes round, and
 *     right-side-out cloth faces it: so with bones, when the body's normal there points toward the
 *     nearest bone's axis instead of away from it, the triangle counts as flipped only when it faces
 *     that bone's axis instead. The rule cannot tell which part the cloth goes round: trunk cloth turned
 *     inside out in the same gap, facing the trunk, is not counted either</li>
 * <li>edge strain: |length / rest length - 1| per edge; area strain: |area / rest area - 1| per triangle</li>
 * <li>penetratingVertices, crossingEdges: {@link BodyContacts#countInside}, {@link BodyContacts#countCrossingEdges}</li>
 * <li>boneCrossingEdges: {@link BoneSet#countEdgesThrough}</li>
 * </ul>
 *
 * @param vertices            #V
 * @param triangles           #F
 * @param edges               #E
 * @param nanVertices         vertices with a non-finite coordinate
 * @param flippedTriangles    triangles facing the body (see above)
 * @param edgeStrainMax       largest edge strain
 * @param edgeStrainMean      mean edge strain
 * @param areaStrainMax       largest area strain
 * @param areaStrainMean      mean area strain
 * @param penetratingVertices cloth vertices inside the body (0 without a body)
 * @param crossingEdges       cloth edges crossing the body surface (0 without a body)
 * @param boneCrossingEdges   cloth edges through a bone capsule (0 without bones)
 */
public record ClothQuality(int vertices, int triangles, int edges, int nanVertices, int flippedTriangles,
                           double edgeStrainMax, double edgeStrainMean, double areaStrainMax, double areaStrainMean,
                           int penetratingVertices, int crossingEdges, int boneCrossingEdges) {
    /** The quality bar for the largest edge strain. */
    public static final double MAX_EDGE_STRAIN = 0.10;
    /** The quality bar for the mean edge strain. */
    public static final double MAX_MEAN_EDGE_STRAIN = 0.02;
    /** Triangles farther than this (metres) from the body are not checked for flips. */
    public static final float FLIP_CHECK_DISTANCE = 0.05f;
    /** How far past perpendicular to the body a front normal must point to count as flipped, degrees. */
    public static final double FLIP_TOLERANCE_DEGREES = 10;
    private static final double FLIP_COS = -Math.sin(Math.toRadians(FLIP_TOLERANCE_DEGREES));

    /**
     * Measures a cloth.
     *
     * @param model the cloth
     * @param pos   #V*3 positions
     * @param body  the body, or null
     * @param bones the bones, or null
     * @return the figures
     */
    public static ClothQuality measure(ClothModel model, float[] pos, Body body, BoneSet bones) {
        int n = model.vertexCount;
        boolean[] bad = new boolean[n];
        int nan = 0;
        for (int v = 0; v < n; v++) {
            bad[v] = !(Float.isFinite(pos[3 * v]) && Float.isFinite(pos[3 * v + 1]) && Float.isFinite(pos[3 * v + 2]));
            if (bad[v]) nan++;
        }
        double eMax = 0, eSum = 0;
        int eCount = 0;
        for (int e = 0; e < model.edgeCount(); e++) {
            int a = model.edges[2 * e], b = model.edges[2 * e + 1];
            if (bad[a] || bad[b]) continue;
            double s = Math.abs(distance(pos, a, b) / model.restLength[e] - 1);
            eMax = Math.max(eMax, s);
            eSum += s;
            eCount++;
        }
        double aMax = 0, aSum = 0;
        int aCount = 0, flipped = 0;
        SurfacePoint sp = new SurfacePoint();
        for (int f = 0; f < model.triangleCount(); f++) {
            int a = model.tri[3 * f], b = model.tri[3 * f + 1], c = model.tri[3 * f + 2];
            if (bad[a] || bad[b] || bad[c]) continue;
            double[] nrm = frontNormal(pos, a, b, c);
            double area = 0.5 * Math.sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
            double s = Math.abs(area / model.restArea[f] - 1);
            aMax = Math.max(aMax, s);
            aSum += s;
            aCount++;
            if (body != null) {
                float gx = (pos[3 * a] + pos[3 * b] + pos[3 * c]) / 3, gy = (pos[3 * a + 1] + pos[3 * b + 1] + pos[3 * c + 1]) / 3,
                        gz = (pos[3 * a + 2] + pos[3 * b + 2] + pos[3 * c + 2]) / 3;
                body.nearest(gx, gy, gz, sp);
                double dot = nrm[0] * sp.nx + nrm[1] * sp.ny + nrm[2] * sp.nz;
                if (sp.distance < FLIP_CHECK_DISTANCE && dot < FLIP_COS * 2 * area && !roundItsLimb(bones, gx, gy, gz, sp, nrm[0], nrm[1], nrm[2], 2 * area)) {
                    flipped++;
                }
            }
        }
        int inside = 0, crossing = 0, through = 0;
        if (body != null) {
            inside = BodyContacts.countInside(body, pos, n);
            crossing = BodyContacts.countCrossingEdges(body, pos, model.edges, model.edgeCount());
        }
        if (bones != null) through = bones.countEdgesThrough(pos, model.edges, model.edgeCount());
        return new ClothQuality(n, model.triangleCount(), model.edgeCount(), nan, flipped,
                eMax, eCount > 0 ? eSum / eCount : 0, aMax, aCount > 0 ? aSum / aCount : 0, inside, crossing, through);
    }

    /**
     * Whether a triangle at (x, y, z) facing its nearest body point sp lies in a gap between body parts
     * and faces out from the nearest bone, so that it is not inside out (see flippedTriangles): false
     * without bones, or where sp's normal points away from that bone's axis (the body test holds there).
     *
     * @param bones the body's bones, or null
     * @param sp    the exact nearest body point to (x, y, z)
     * @param len   the length of the triangle's normal (nx, ny, nz)
     * @return whether the triangle goes round its limb right side out
     */
    static boolean roundItsLimb(BoneSet bones, float x, float y, float z, SurfacePoint sp, double nx, double ny, double nz, double len) {
        if (bones == null || bones.bones().isEmpty()) return false;
        Bone nearest = null;
        float best = Float.POSITIVE_INFINITY;
        for (Bone b : bones.bones()) {
            float d = b.distanceToAxis(x, y, z) - b.radius();
            if (d < best) {
                best = d;
                nearest = b;
            }
        }
        if (nearest == null) return false;
        double[] out = nearest.fromAxis(x, y, z, new double[3]);
        double ol = Math.sqrt(out[0] * out[0] + out[1] * out[1] + out[2] * out[2]);
        if (!(ol > 0)) return false;
        // the body point's normal leans toward the bone's axis: it belongs to another part
        if (out[0] * sp.nx + out[1] * sp.ny + out[2] * sp.nz >= 0) return false;
        return nx * out[0] + ny * out[1] + nz * out[2] >= FLIP_COS * len * ol;
    }

    private static double distance(float[] p, int a, int b) {
        double dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    private static double[] frontNormal(float[] p, int a, int b, int c) {
        double ux = p[3 * b] - p[3 * a], uy = p[3 * b + 1] - p[3 * a + 1], uz = p[3 * b + 2] - p[3 * a + 2];
        double vx = p[3 * c] - p[3 * a], vy = p[3 * c + 1] - p[3 * a + 1], vz = p[3 * c + 2] - p[3 * a + 2];
        return new double[] {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
    }

    /** @return whether the figures meet the quality bars: no NaN, flip, penetrating vertex or crossing edge; edge strain max ≤ 10 %, mean ≤ 2 % */
    public boolean meetsBars() {
        return nanVertices == 0 && flippedTriangles == 0 && penetratingVertices == 0 && crossingEdges == 0
                && edgeStrainMax <= MAX_EDGE_STRAIN && edgeStrainMean <= MAX_MEAN_EDGE_STRAIN;
    }
}
