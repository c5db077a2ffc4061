package dev.kitsuke.wrap;

import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.pattern.PatternMesh;

/**
 * A dressed garment.
 *
 * @param mesh     the meshed pattern it was made from
 * @param model    the cloth (the mesh's triangles, or more where the wrap refined it)
 * @param state    its positions on the body, tracked
 * @param quality  its quality figures, measured by the exact checks
 * @param millis   how long the wrap took (milliseconds, wall clock)
 * @param triPiece #F piece of each of the cloth's triangles
 * @param cornerUv #F*6 rest (u, v) of each of the cloth's triangle corners in its piece's frame, metres
 *                 (as {@link PatternMesh#cornerUv()} has them)
 */
public record WrapResult(PatternMesh mesh, ClothModel model, ClothState state, ClothQuality quality, long millis,
                         int[] triPiece, float[] cornerUv) {
    /**
     * A garment whose cloth has the mesh's triangles.
     *
     * @param mesh    the meshed pattern
     * @param model   the cloth, with the mesh's triangles
     * @param state   its state
     * @param quality its quality figures
     * @param millis  how long the wrap took
     */
    public WrapResult(PatternMesh mesh, ClothModel model, ClothState state, ClothQuality quality, long millis) {
        this(mesh, model, state, quality, millis, mesh.triPiece(), mesh.cornerUv());
    }
}
