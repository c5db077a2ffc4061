package dev.kitsuke.project;

import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import java.util.Arrays;
import java.util.Objects;

/**
 * A garment on the body as a project holds it: the pattern it was wrapped from, its meshed pattern,
 * the cloth (refined or not) and where its vertices are, with pins. The arrays are shared, not
 * copied: treat them as read-only.
 * <ul>
 * <li>{@code positions}: #V*3 packed xyz, metres, V the cloth's vertex count</li>
 * <li>{@code pinned}: the pinned vertices, ascending, no repeats</li>
 * <li>{@code triPiece}, {@code cornerUv}: #F and #F*6, F the cloth's triangle count: the piece of each
 * triangle and the rest (u, v) of its corners in that piece's frame; the mesh's own when the cloth has the
 * mesh's triangles, null for a refined cloth of a project that did not keep them</li>
 * </ul>
 *
 * @param pattern    the pattern the garment was wrapped from (with the strokes used)
 * @param mesh       that pattern meshed: rest coordinates, triangles and piece of each triangle
 * @param model      the cloth: the mesh as wrapped, or refined since
 * @param positions  #V*3 where the cloth is now
 * @param pinned     ascending vertex indices held still
 * @param wrapMillis how long the wrap took, milliseconds (shown with the garment's figures)
 * @param triPiece   #F the piece of each of the cloth's triangles, or null (see above)
 * @param cornerUv   #F*6 the rest (u, v) of each of the cloth's triangle corners, or null with triPiece
 */
public record GarmentState(Pattern pattern, PatternMesh mesh, ClothModel model, float[] positions, int[] pinned, long wrapMillis,
                           int[] triPiece, float[] cornerUv) {
    /**
     * @throws IllegalArgumentException when the positions or pins do not fit the cloth, a position is
     *                                  not finite, or the mesh's pieces are not the pattern's
     */
    public GarmentState {
        Objects.requireNonNull(pattern, "pattern");
        Objects.requireNonNull(mesh, "mesh");
        Objects.requireNonNull(model, "model");
        if (positions.length != 3 * model.vertexCount) {
            throw new IllegalArgumentException("positions hold " + positions.length + " values, the cloth has " + model.vertexCount + " vertices");
        }
        for (int i = 0; i < positions.length; i++) {
            if (!Float.isFinite(positions[i])) throw new IllegalArgumentException("position " + i / 3 + " is not finite");
        }
        for (int i = 0; i < pinned.length; i++) {
            if (pinned[i] < 0 || pinned[i] >= model.vertexCount) throw new IllegalArgumentException("pinned vertex " + pinned[i] + " out of range");
            if (i > 0 && pinned[i] <= pinned[i - 1]) throw new IllegalArgumentException("pinned vertices must ascend without repeats");
        }
        if (mesh.pieceCount() != pattern.pieces().size()) {
            throw new IllegalArgumentException("the mesh has " + mesh.pieceCount() + " pieces, the pattern " + pattern.pieces().size());
        }
        if (wrapMillis < 0) throw new IllegalArgumentException("wrap time must not be negative");
        if ((triPiece == null) != (cornerUv == null)) throw new IllegalArgumentException("triPiece and cornerUv go together");
        int nf = model.triangleCount();
        if (triPiece != null && (triPiece.length != nf || cornerUv.length != 6 * nf)) {
            throw new IllegalArgumentException("triPiece and cornerUv must have 1 and 6 values a triangle of the cloth's " + nf);
        }
        if (triPiece != null) {
            for (int p : triPiece) if (p < 0 || p >= pattern.pieces().size()) throw new IllegalArgumentException("triangle piece " + p + " out of range");
        }
    }

    /**
     * A garment whose triangles' pieces and rest corners are the mesh's (null for a refined cloth, which
     * has other triangles).
     *
     * @param pattern    the pattern it was wrapped from
     * @param mesh       its mesh
     * @param model      the cloth
     * @param positions  #V*3 positions now
     * @param pinned     ascending pinned vertices
     * @param wrapMillis how long the wrap took
     */
    public GarmentState(Pattern pattern, PatternMesh mesh, ClothModel model, float[] positions, int[] pinned, long wrapMillis) {
        this(pattern, mesh, model, positions, pinned, wrapMillis, meshOwn(mesh, model) ? mesh.triPiece() : null,
                meshOwn(mesh, model) ? mesh.cornerUv() : null);
    }

    private static boolean meshOwn(PatternMesh mesh, ClothModel model) {
        return Arrays.equals(mesh.tri(), model.tri);
    }

    /** @return whether the cloth's triangles are the mesh's (so triPiece and cornerUv are the mesh's too) */
    public boolean unrefined() {
        return meshOwn(mesh, model);
    }

    /**
     * @param pattern    the pattern it was wrapped from
     * @param mesh       its mesh
     * @param model      the cloth
     * @param pos        #V*3 positions now (copied)
     * @param pinned     #V pins now
     * @param wrapMillis how long the wrap took
     * @param triPiece   #F the piece of each of the cloth's triangles (taken as not known when it covers other triangles)
     * @param cornerUv   #F*6 the rest corners of the cloth's triangles in their pieces' frames
     * @return the garment's state
     */
    public static GarmentState of(Pattern pattern, PatternMesh mesh, ClothModel model, float[] pos, boolean[] pinned, long wrapMillis,
                                  int[] triPiece, float[] cornerUv) {
        int n = 0;
        for (boolean p : pinned) if (p) n++;
        int[] pins = new int[n];
        n = 0;
        for (int v = 0; v < pinned.length; v++) if (pinned[v]) pins[n++] = v;
        // pieces that do not cover the cloth's triangles (a refined cloth of an older project took the mesh's) are not known
        boolean known = triPiece != null && cornerUv != null && triPiece.length == model.triangleCount() && cornerUv.length == 6 * model.triangleCount();
        return new GarmentState(pattern, mesh, model, pos.clone(), pins, wrapMillis, known ? triPiece : null, known ? cornerUv : null);
    }

    /**
     * @param pattern    the pattern it was wrapped from
     * @param mesh       its mesh
     * @param model      the cloth
     * @param state      the cloth's state now (positions and pins are copied)
     * @param wrapMillis how long the wrap took
     * @param triPiece   #F the piece of each of the cloth's triangles
     * @param cornerUv   #F*6 the rest corners of the cloth's triangles in their pieces' frames
     * @return the garment's state
     */
    public static GarmentState of(Pattern pattern, PatternMesh mesh, ClothModel model, ClothState state, long wrapMillis, int[] triPiece,
                                  float[] cornerUv) {
        return of(pattern, mesh, model, state.pos, state.pinned, wrapMillis, triPiece, cornerUv);
    }

    /** @return a new cloth state at these positions with these pins, not yet tracked on the body */
    public ClothState state() {
        ClothState s = ClothState.of(model, positions);
        for (int v : pinned) s.pinned[v] = true;
        return s;
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof GarmentState g)) return false;
        PatternMesh a = mesh, b = g.mesh;
        return pattern.equals(g.pattern) && wrapMillis == g.wrapMillis && Arrays.equals(positions, g.positions) && Arrays.equals(pinned, g.pinned)
                && Arrays.equals(a.tri(), b.tri()) && Arrays.equals(a.cornerUv(), b.cornerUv()) && Arrays.equals(a.triPiece(), b.triPiece())
                && Arrays.equals(a.vertexUv(), b.vertexUv()) && Arrays.equals(a.vertexPiece(), b.vertexPiece())
                && Arrays.equals(a.layoutPos(), b.layoutPos()) && a.edgeLength() == b.edgeLength()
                && model.vertexCount == g.model.vertexCount && Arrays.equals(model.tri, g.model.tri) && Arrays.equals(model.restUv, g.model.restUv)
                && Arrays.equals(model.level, g.model.level) && Arrays.equals(model.pendingCorner, g.model.pendingCorner)
                && Arrays.equals(triPiece, g.triPiece) && Arrays.equals(cornerUv, g.cornerUv);
    }

    @Override
    public int hashCode() {
        return Objects.hash(pattern, Arrays.hashCode(positions), Arrays.hashCode(pinned), Arrays.hashCode(model.tri));
    }

    @Override
    public String toString() {
        return "GarmentState[" + model.vertexCount + " vertices, " + model.triangleCount() + " triangles, " + pinned.length + " pinned]";
    }
}
