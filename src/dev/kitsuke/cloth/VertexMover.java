package dev.kitsuke.cloth;

/**
 * The per-vertex phases of a {@link Relaxer} iteration (PAPER.md A3): the gravity step with friction,
 * applying the accumulated corrections, the collision projection onto the tracked body points and
 * holding the pins. Loops over packed arrays; no allocation.
 */
final class VertexMover {
    private VertexMover() {
    }

    /**
     * Moves each free vertex {@code step} toward -Y; a vertex touching the body keeps only (1 - friction)
     * of the step's part along the body (tangential), all of its part into the body (which the collision
     * step then takes back). A pinned vertex stays, and its position goes into {@code held} for
     * {@link #holdPins}.
     *
     * @param contact #V touching flags, or null without a body
     * @param normal  #V*3 body normals at the tracked points (read where contact is true)
     * @param held    #V*3 receives the positions of the pinned vertices (the others are left alone)
     * @param taut    #V vertices gravity leaves alone (their weight is carried by the cloth), or null for none
     */
    static void gravity(float[] p, boolean[] pinned, boolean[] contact, float[] normal, int n, float step, float friction, float[] held,
                        boolean[] taut) {
        for (int v = 0; v < n; v++) {
            int i = 3 * v;
            if (pinned[v]) {
                held[i] = p[i];
                held[i + 1] = p[i + 1];
                held[i + 2] = p[i + 2];
                continue;
            }
            if (taut != null && taut[v]) continue;
            if (contact != null && contact[v]) {
                // g = -step*Y; keep g_n + (1 - friction) g_t, i.e. add friction*step*(Y - ny*n)
                float ny = normal[i + 1], k = friction * step;
                p[i] -= k * ny * normal[i];
                p[i + 1] += -step + k * (1 - ny * ny);
                p[i + 2] -= k * ny * normal[i + 2];
            } else {
                p[i + 1] -= step;
            }
        }
    }

    /** p += ws * accS * scaleS + wb * accB * scaleB per free vertex; clears both accumulators. */
    static void apply(float[] p, float[] accS, float[] scaleS, float ws, float[] accB, float[] scaleB, float wb, boolean[] pinned, int n) {
        gather(p, accS, null, null, null, null, null, scaleS, ws, accB, null, null, null, null, null, scaleB, wb, pinned, 0, n);
    }

    /**
     * {@link #apply} for vertices v0..v1-1 of a split phase: a shared vertex adds up its corners' stretch
     * pulls in triangle order and its hinges' bending corrections in hinge order from the slots, as the
     * accumulators would have added them, so the result is the same bit for bit; the others take the
     * accumulators. Clears the accumulators of v0..v1-1.
     *
     * @param sharedS     #V whether a vertex's stretch pulls are in the slots, or null for none (then the
     *                    other stretch slot arrays are not read)
     * @param cornerStart #V+1: vertex v's corners are corners[cornerStart[v] .. cornerStart[v+1]), ascending
     * @param corners     #F*3 corner indices 3f + k
     * @param triSlots    #F*9 pulls, corner c's at 3c ({@link ShapeMatcher#match})
     * @param activeTri   #F triangles taking part (the others wrote no slots), or null for all
     * @param sharedB     #V whether a vertex's bending corrections are in the slots, or null for none
     * @param hingeStart  #V+1: vertex v's hinges are hingeRefs[hingeStart[v] .. hingeStart[v+1]), ascending
     * @param hingeRefs   4e + r: hinge e with the vertex as its r-th of (a, b, c, d)
     * @param hingeSlots  #B*9 corrections of c, d, and a and b ({@link HingeFlattener#flatten})
     * @param hingeDone   #B whether hinge e wrote slots
     */
    static void gather(float[] p, float[] accS, boolean[] sharedS, int[] cornerStart, int[] corners, float[] triSlots, boolean[] activeTri,
                       float[] scaleS, float ws, float[] accB, boolean[] sharedB, int[] hingeStart, int[] hingeRefs, float[] hingeSlots,
                       boolean[] hingeDone, float[] scaleB, float wb, boolean[] pinned, int v0, int v1) {
        for (int v = v0; v < v1; v++) {
            int i = 3 * v;
            float sx = accS[i], sy = accS[i + 1], sz = accS[i + 2], bx = accB[i], by = accB[i + 1], bz = accB[i + 2];
            if (sharedS != null && sharedS[v]) {
                for (int k = cornerStart[v]; k < cornerStart[v + 1]; k++) {
                    int c = corners[k];
                    if (activeTri != null && !activeTri[c / 3]) continue;
                    sx += triSlots[3 * c];
                    sy += triSlots[3 * c + 1];
                    sz += triSlots[3 * c + 2];
                }
            }
            if (sharedB != null && sharedB[v]) {
                for (int k = hingeStart[v]; k < hingeStart[v + 1]; k++) {
                    int ref = hingeRefs[k], e = ref >> 2, role = ref & 3;
                    if (!hingeDone[e]) continue;
                    // slots: c at 0, d at 3, a and b at 6
                    int o = 9 * e + (role == 2 ? 0 : role == 3 ? 3 : 6);
                    bx += hingeSlots[o];
                    by += hingeSlots[o + 1];
                    bz += hingeSlots[o + 2];
                }
            }
            if (!pinned[v]) {
                float ks = ws * scaleS[v], kb = wb * scaleB[v];
                p[i] += ks * sx + kb * bx;
                p[i + 1] += ks * sy + kb * by;
                p[i + 2] += ks * sz + kb * bz;
            }
            accS[i] = 0;
            accS[i + 1] = 0;
            accS[i + 2] = 0;
            accB[i] = 0;
            accB[i + 1] = 0;
            accB[i + 2] = 0;
        }
    }

    /**
     * Collision of vertex v: closer than offset to its tracked point (or inside), it goes to offset along
     * the point's normal unless pinned; it touches when closer than offset + slack.
     *
     * @return the squared distance the vertex moved (0 when it stayed)
     */
    static float collide(float[] p, float[] closest, float[] normal, boolean[] pinned, boolean[] contact, float offset, float slack, int v) {
        int i = 3 * v;
        float nx = normal[i], ny = normal[i + 1], nz = normal[i + 2];
        float cx = closest[i], cy = closest[i + 1], cz = closest[i + 2];
        float px = p[i], py = p[i + 1], pz = p[i + 2];
        float s = (px - cx) * nx + (py - cy) * ny + (pz - cz) * nz;
        if (s < offset && !pinned[v]) {
            float qx = cx + offset * nx, qy = cy + offset * ny, qz = cz + offset * nz;
            p[i] = qx;
            p[i + 1] = qy;
            p[i + 2] = qz;
            contact[v] = true;
            return (qx - px) * (qx - px) + (qy - py) * (qy - py) + (qz - pz) * (qz - pz);
        }
        contact[v] = s < offset + slack;
        return 0;
    }

    /** Notes the positions of the pinned vertices in {@code held} for {@link #holdPins} (as {@link #gravity} does). */
    static void notePins(float[] p, boolean[] pinned, int n, float[] held) {
        for (int v = 0; v < n; v++) {
            if (pinned[v]) System.arraycopy(p, 3 * v, held, 3 * v, 3);
        }
    }

    /** Puts the pinned vertices back where {@link #gravity} found them. */
    static void holdPins(float[] p, float[] held, boolean[] pinned, int n) {
        for (int v = 0; v < n; v++) {
            if (pinned[v]) System.arraycopy(held, 3 * v, p, 3 * v, 3);
        }
    }
}
