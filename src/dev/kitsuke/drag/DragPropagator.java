package dev.kitsuke.drag;

import dev.kitsuke.cloth.ClothModel;
import java.util.Arrays;
import org.joml.Quaternionf;
import org.joml.Vector3f;

/**
 * The kernels of a drag event (PAPER.md A2.2): propagation of the drag vector down a
 * {@link DependencyTree}, turned at each step by the smallest rotation between the normals at parent and
 * child, and its application to the positions with the attenuation. Static and allocation-free; the
 * caller passes the scratch.
 */
public final class DragPropagator {
    /**
     * Normals turning by more than this (cosine) between neighbours are not a surface direction but a jump
     * (the tracked points lie on different parts of the body, or a fold): the vector goes on unturned.
     */
    static final float JUMP_COS = -0.5f;

    private DragPropagator() {
    }

    /**
     * Fills the drag vector of every reached vertex: the root gets (dx, dy, dz); every other vertex its
     * parent's vector turned by the rotation taking the parent's normal to its own (so a vector tangent
     * to the surface at the parent stays tangent at the child, Fig. 10).
     *
     * @param tree   the tree (its order puts parents first)
     * @param normal #V*3 unit normals to follow (the body's at the tracked points, or the cloth's); where a
     *               normal is missing (zero, e.g. a cloth with no body) the vector goes on unturned
     * @param vec    #V*3 receives the drag vectors of the reached vertices
     * @param q      scratch rotation
     * @param t      scratch vector
     */
    public static void propagate(DependencyTree tree, float[] normal, float dx, float dy, float dz, float[] vec, Quaternionf q, Vector3f t) {
        int[] order = tree.order, parent = tree.parent;
        if (tree.count == 0) return;
        int r = 3 * tree.root;
        vec[r] = dx;
        vec[r + 1] = dy;
        vec[r + 2] = dz;
        for (int i = 1; i < tree.count; i++) {
            int v = 3 * order[i], p = 3 * parent[order[i]];
            float ax = normal[p], ay = normal[p + 1], az = normal[p + 2];
            float bx = normal[v], by = normal[v + 1], bz = normal[v + 2];
            float c = ax * bx + ay * by + az * bz;
            boolean unit = ax * ax + ay * ay + az * az > 0.5f && bx * bx + by * by + bz * bz > 0.5f;
            if (!unit || !(c > JUMP_COS) || c >= 1f) {
                // the same normal (nothing to turn), a jump (no surface direction to follow), or no normal at all
                vec[v] = vec[p];
                vec[v + 1] = vec[p + 1];
                vec[v + 2] = vec[p + 2];
                continue;
            }
            q.rotationTo(ax, ay, az, bx, by, bz).transform(vec[p], vec[p + 1], vec[p + 2], t);
            vec[v] = t.x;
            vec[v + 1] = t.y;
            vec[v + 2] = t.z;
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
