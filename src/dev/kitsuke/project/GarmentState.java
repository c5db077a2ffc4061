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
 * </ul>
 *
 * @param pattern    the pattern the garment was wrapped from (with the strokes used)
 * @param mesh       that pattern meshed: rest coordinates, triangles and piece of each triangle
 * @param model      the cloth: the mesh as wrapped, or refined since
 * @param positions  #V*3 where the cloth is now
 * @param pinned     ascending vertex indices held still
 * @param wrapMillis how long the wrap took, milliseconds (shown with the garment's figures)
 */
public record GarmentState(Pattern pattern, PatternMesh mesh, ClothModel model, float[] positions, int[] pinned, long wrapMillis) {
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
    }

    /**
     * @param pattern    the pattern it was wrapped from
     * @param mesh       its mesh
     * @param model      the cloth
     * @param pos        #V*3 positions now (copied)
     * @param pinned     #V pins now
     * @param wrapMillis how long the wrap took
     * @return the garment's state
     */
    public static GarmentState of(Pattern pattern, PatternMesh mesh, ClothModel model, float[] pos, boolean[] pinned, long wrapMillis) {
        int n = 0;
        for (boolean p : pinned) if (p) n++;
        int[] pins = new int[n];
        n = 0;
        for (int v = 0; v < pinned.length; v++) if (pinned[v]) pins[n++] = v;
        return new GarmentState(pattern, mesh, model, pos.clone(), pins, wrapMillis);
    }

    /**
     * @param pattern    the pattern it was wrapped from
     * @param mesh       its mesh
     * @param model      the cloth
     * @param state      the cloth's state now (positions and pins are copied)
     * @param wrapMillis how long the wrap took
     * @return the garment's state
     */
    public static GarmentState of(Pattern pattern, PatternMesh mesh, ClothModel model, ClothState state, long wrapMillis) {
        return of(pattern, mesh, model, state.pos, state.pinned, wrapMillis);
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
                && Arrays.equals(model.level, g.model.level) && Arrays.equals(model.pendingCorner, g.model.pendingCorner);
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
