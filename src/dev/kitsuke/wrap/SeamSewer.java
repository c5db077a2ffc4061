package dev.kitsuke.wrap;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.Relaxer;

/**
 * Closes the seams of a cloth grown piece by piece ({@link SeamSplit}) in steps instead of at once: at
 * each step every seam copy moves part of the way to the mean of its vertex's copies and is held there
 * while the rest of the cloth relaxes toward it, so a gap or an overlap between two pieces is taken up
 * across the pieces rather than folded into the rows next to the seam.
 */
final class SeamSewer {
    private SeamSewer() {
    }

    /**
     * Sews the placed copies together; afterwards the copies of each welded vertex coincide.
     *
     * @param split      the split cloth
     * @param state      its state (#C copies); {@code pinned} is cleared on return
     * @param placedCopy #C the copies placed so far (the others are held)
     * @param placedTri  #F the triangles placed so far
     * @param relaxer    the split cloth's relaxer
     * @param body       the body (seam copies are kept outside it)
     * @param offset     distance kept from the body, metres
     * @param steps      sewing steps (&gt; 0)
     * @param iterations relaxation iterations per step
     */
    static void sew(SeamSplit split, ClothState state, boolean[] placedCopy, boolean[] placedTri, Relaxer relaxer, Body body,
                    float offset, int steps, int iterations) {
        int nc = split.copyCount();
        int nv = 0;
        for (int v : split.vertexOf) nv = Math.max(nv, v + 1);
        int[] count = new int[nv];
        for (int c = 0; c < nc; c++) if (placedCopy[c]) count[split.vertexOf[c]]++;
        boolean[] seam = new boolean[nc];
        for (int c = 0; c < nc; c++) seam[c] = placedCopy[c] && count[split.vertexOf[c]] > 1;
        double[] mean = new double[3 * nv];
        float[] p = state.pos;
        SurfacePoint sp = new SurfacePoint();
        for (int c = 0; c < nc; c++) state.pinned[c] = !placedCopy[c] || seam[c];
        relaxer.setActive(placedTri, placedCopy);
        for (int s = 0; s < steps; s++) {
            // the mean of each seam vertex's copies, from where they are now
            java.util.Arrays.fill(mean, 0);
            for (int c = 0; c < nc; c++) {
                if (!seam[c]) continue;
                int v = split.vertexOf[c];
                for (int k = 0; k < 3; k++) mean[3 * v + k] += p[3 * c + k] / count[v];
            }
            // each copy 1/(steps left) of the way there: the last step closes the seam
            double frac = 1.0 / (steps - s);
            for (int c = 0; c < nc; c++) {
                if (!seam[c]) continue;
                int v = split.vertexOf[c];
                for (int k = 0; k < 3; k++) p[3 * c + k] += (float) (frac * (mean[3 * v + k] - p[3 * c + k]));
                // at the last step the copies coincide, and the same point is pushed out the same way
                pushOut(body, p, c, offset, sp);
            }
            // the rest of the cloth follows the held seams
            relaxer.relax(state, iterations);
        }
        java.util.Arrays.fill(state.pinned, false);
        relaxer.setActive(null, null);
    }

    /**
     * Puts point c at the offset from the body when it lies inside or closer (a mean of two outside points
     * may lie inside); sp is left at its nearest body point.
     */
    static void pushOut(Body body, float[] p, int c, float offset, SurfacePoint sp) {
        float x = p[3 * c], y = p[3 * c + 1], z = p[3 * c + 2];
        body.nearest(x, y, z, sp);
        if (sp.outside(x, y, z) && sp.distance >= offset) return;
        p[3 * c] = sp.x + offset * sp.nx;
        p[3 * c + 1] = sp.y + offset * sp.ny;
        p[3 * c + 2] = sp.z + offset * sp.nz;
    }
}
