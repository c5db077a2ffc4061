package dev.kitsuke.wrap;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfaceTracker;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.Sqrt3Refiner;

/**
 * Refines a wrapped garment where its edges may cut into the body ({@link Sqrt3Refiner}, the Refine
 * control) and carries each triangle's piece and pattern rest coordinates over to the refined cloth,
 * so the garment file and cloth strokes still know where each triangle lies on the pattern.
 * <p>
 * A refined triangle's piece: a corner that is an old vertex has exactly the rest point of one of
 * that vertex's old corners (refinement copies them), and the rest point names the piece (the two
 * sides of a seam have different rest points); a triangle whose corners are all new takes the piece
 * of a new corner, which belongs to the one piece it was made in.
 */
final class GarmentRefiner {
    /**
     * A refined garment.
     *
     * @param model    the cloth (the old one when nothing was split)
     * @param state    its state, tracked
     * @param triPiece #F piece of each triangle
     * @param cornerUv #F*6 rest coordinates of each corner in its piece's own frame (as the pattern has them)
     * @param split    triangles split
     */
    record Refined(ClothModel model, ClothState state, int[] triPiece, float[] cornerUv, int split) {
    }

    private GarmentRefiner() {
    }

    /**
     * @param model    the cloth; its rest corners are mirrored (u to -u) for the pieces in {@code mirrored}
     * @param state    its state, tracked
     * @param triPiece #F piece of each triangle
     * @param mirrored per piece, whether the cloth's rest corners are mirrored from the pattern's
     * @param body     the body
     * @param offset   cloth offset (new vertices closer to the body are pushed out to it)
     * @param rounds   refinement rounds at most
     * @return the refined garment
     */
    static Refined refine(ClothModel model, ClothState state, int[] triPiece, boolean[] mirrored, Body body, float offset, int rounds) {
        Sqrt3Refiner.Refined r = Sqrt3Refiner.refine(model, state, new SurfaceTracker(body), offset, Sqrt3Refiner.Limits.defaults(), rounds);
        ClothModel m = r.model();
        int[] piece = r.split() == 0 ? triPiece : pieces(model, triPiece, m);
        float[] uv = m.restUv.clone();
        for (int f = 0; f < m.triangleCount(); f++) {
            if (!mirrored[piece[f]]) continue;
            for (int k = 0; k < 3; k++) uv[6 * f + 2 * k] = -uv[6 * f + 2 * k];
        }
        return new Refined(m, r.state(), piece, uv, r.split());
    }

    /** The piece of each refined triangle (see the class comment). */
    static int[] pieces(ClothModel old, int[] oldPiece, ClothModel m) {
        int nf = m.triangleCount(), oldV = old.vertexCount;
        int[] piece = new int[nf];
        int[] newPiece = new int[m.vertexCount - oldV];
        java.util.Arrays.fill(piece, -1);
        java.util.Arrays.fill(newPiece, -1);
        for (boolean changed = true; changed; ) {
            changed = false;
            for (int f = 0; f < nf; f++) {
                if (piece[f] >= 0) continue;
                for (int k = 0; k < 3 && piece[f] < 0; k++) {
                    int v = m.tri[3 * f + k];
                    piece[f] = v < oldV ? oldPieceAt(old, oldPiece, v, m.restUv[6 * f + 2 * k], m.restUv[6 * f + 2 * k + 1]) : newPiece[v - oldV];
                }
                if (piece[f] < 0) continue;
                changed = true;
                for (int k = 0; k < 3; k++) {
                    int v = m.tri[3 * f + k];
                    if (v >= oldV) newPiece[v - oldV] = piece[f];
                }
            }
        }
        for (int f = 0; f < nf; f++) {
            if (piece[f] < 0) throw new IllegalStateException("refined triangle " + f + " has no piece");
        }
        return piece;
    }

    /** The piece of the old corner of vertex v with rest point (u, w), or -1. */
    private static int oldPieceAt(ClothModel old, int[] oldPiece, int v, float u, float w) {
        for (int i = old.vertexTriStart[v]; i < old.vertexTriStart[v + 1]; i++) {
            int f = old.vertexTris[i];
            int k = old.cornerOf(f, v);
            if (old.restUv[6 * f + 2 * k] == u && old.restUv[6 * f + 2 * k + 1] == w) return oldPiece[f];
        }
        return -1;
    }
}
