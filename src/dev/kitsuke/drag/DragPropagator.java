package dev.kitsuke.drag;

import dev.kitsuke.cloth.ClothModel;
import java.util.Arrays;

/**
 * The kernels of a drag event (PAPER.md A2.2): propagation of the drag vector down a
 * {@link DependencyTree}, turned at each step to follow the surface, and its application to the
 * positions with the attenuation. Static and allocation-free; the caller passes the scratch.
 * <p>
 * The turn is a rotation about the up axis (+Y) only: each vertex carries its parent's vector turned by
 * the angle between the horizontal parts of their normals, then lays it onto its own tangent plane
 * (keeping its length where the plane holds enough of it). Around the torso this is the smallest
 * rotation between the normals (the vector goes round with the surface, so a sideways drag turns the
 * garment about the body, Fig. 6); over the shoulders it keeps "down" down, where the smallest rotation
 * would turn a downward drag on the front into an upward one on the back (parallel transport over a
 * cap), tearing the garment where those paths meet the ones around the sides.
 */
public final class DragPropagator {
    /** A normal whose horizontal part is shorter than this gives no heading; the vertex keeps its parent's. */
    static final float MIN_HEADING = 0.3f;
    /** A vector whose tangent part is at least this fraction of its length is laid on the plane at full length. */
    static final float FULL_TANGENT = 0.5f;

    private DragPropagator() {
    }

    /**
     * Fills the drag vector of every reached vertex: the root gets (dx, dy, dz); every other vertex its
     * parent's carried vector turned about +Y from the parent's heading to its own (the horizontal
     * direction of its normal, or the parent's where the normal is near vertical), then laid onto the
     * tangent plane of its normal: scaled back to full length when the tangent part keeps at least
     * {@value #FULL_TANGENT} of it, else to twice the tangent part (so a drag along the normal fades out
     * smoothly instead of pointing anywhere).
     *
     * @param tree    the tree (its order puts parents first)
     * @param normal  #V*3 unit normals to follow (the body's at the tracked points, or the cloth's); where
     *                a normal is missing (zero, e.g. a cloth with no body) the vector goes on unturned
     * @param carried #V*3 scratch: the turned vectors before they are laid onto the tangent planes
     * @param heading #V*2 scratch: each vertex's heading (x, z), unit
     * @param vec     #V*3 receives the drag vectors of the reached vertices
     */
    public static void propagate(DependencyTree tree, float[] normal, float dx, float dy, float dz, float[] carried,
                                 float[] heading, float[] vec) {
        int[] order = tree.order, parent = tree.parent;
        if (tree.count == 0) return;
        int r = tree.root;
        carried[3 * r] = vec[3 * r] = dx;
        carried[3 * r + 1] = vec[3 * r + 1] = dy;
        carried[3 * r + 2] = vec[3 * r + 2] = dz;
        // the root's heading: its normal's horizontal part, or the front (+Z) under a near-vertical normal
        float hx = normal[3 * r], hz = normal[3 * r + 2];
        float hl = (float) Math.sqrt(hx * hx + hz * hz);
        heading[2 * r] = hl > 1e-3f ? hx / hl : 0;
        heading[2 * r + 1] = hl > 1e-3f ? hz / hl : 1;
        for (int i = 1; i < tree.count; i++) {
            int v = order[i], p = parent[v];
            int k = 3 * v, pk = 3 * p;
            float nx = normal[k], ny = normal[k + 1], nz = normal[k + 2];
            // heading: own where the normal leans enough to the side, else the parent's
            float ax = heading[2 * p], az = heading[2 * p + 1];
            float bx = ax, bz = az;
            float l = (float) Math.sqrt(nx * nx + nz * nz);
            if (l >= MIN_HEADING) {
                bx = nx / l;
                bz = nz / l;
            }
            heading[2 * v] = bx;
            heading[2 * v + 1] = bz;
            // carry: the parent's vector turned about +Y from heading a to heading b
            float c = ax * bx + az * bz, sn = az * bx - ax * bz;
            float x = carried[pk], y = carried[pk + 1], z = carried[pk + 2];
            float cx = c * x + sn * z, cz = -sn * x + c * z;
            carried[k] = cx;
            carried[k + 1] = y;
            carried[k + 2] = cz;
            // lay onto the tangent plane (no normal: as carried)
            if (nx * nx + ny * ny + nz * nz < 0.5f) {
                vec[k] = cx;
                vec[k + 1] = y;
                vec[k + 2] = cz;
                continue;
            }
            float d = cx * nx + y * ny + cz * nz;
            float tx = cx - d * nx, ty = y - d * ny, tz = cz - d * nz;
            float full2 = cx * cx + y * y + cz * cz, t2 = tx * tx + ty * ty + tz * tz;
            float s = t2 >= FULL_TANGENT * FULL_TANGENT * full2 ? (t2 > 0 ? (float) Math.sqrt(full2 / t2) : 0) : 1 / FULL_TANGENT;
            vec[k] = s * tx;
            vec[k + 1] = s * ty;
            vec[k + 2] = s * tz;
        }
    }

    /**
     * Moves the reached, unpinned vertices by their attenuated drag vectors.
     *
     * @param tree   the tree
     * @param vec    #V*3 drag vectors
     * @param pinned #V pins (never moved)
     * @param pos    #V*3 positions, moved
     */
    public static void apply(DependencyTree tree, float[] vec, boolean[] pinned, float[] pos) {
        int[] order = tree.order;
        float[] att = tree.attenuation;
        for (int i = 0; i < tree.count; i++) {
            int v = order[i];
            float a = att[v];
            if (pinned[v] || a == 0) continue;
            int k = 3 * v;
            pos[k] += a * vec[k];
            pos[k + 1] += a * vec[k + 1];
            pos[k + 2] += a * vec[k + 2];
        }
    }

    /**
     * Area-weighted vertex normals of the cloth (the sum of its triangles' front normals, unit length),
     * for propagation along the cloth's own surface.
     *
     * @param model the cloth
     * @param pos   #V*3 positions
     * @param dest  #V*3 receives the unit normals (0 where a vertex has no area)
     * @return dest
     */
    public static float[] clothNormals(ClothModel model, float[] pos, float[] dest) {
        Arrays.fill(dest, 0f);
        int[] t = model.tri;
        for (int f = 0; f < t.length / 3; f++) {
            int a = 3 * t[3 * f], b = 3 * t[3 * f + 1], c = 3 * t[3 * f + 2];
            float ux = pos[b] - pos[a], uy = pos[b + 1] - pos[a + 1], uz = pos[b + 2] - pos[a + 2];
            float vx = pos[c] - pos[a], vy = pos[c + 1] - pos[a + 1], vz = pos[c + 2] - pos[a + 2];
            float nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            dest[a] += nx;
            dest[a + 1] += ny;
            dest[a + 2] += nz;
            dest[b] += nx;
            dest[b + 1] += ny;
            dest[b + 2] += nz;
            dest[c] += nx;
            dest[c + 1] += ny;
            dest[c + 2] += nz;
        }
        for (int i = 0; i < dest.length; i += 3) {
            float l = (float) Math.sqrt(dest[i] * dest[i] + dest[i + 1] * dest[i + 1] + dest[i + 2] * dest[i + 2]);
            if (l > 0) {
                dest[i] /= l;
                dest[i + 1] /= l;
                dest[i + 2] /= l;
            }
        }
        return dest;
    }
}
