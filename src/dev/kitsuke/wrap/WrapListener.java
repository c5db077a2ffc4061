package dev.kitsuke.wrap;

import dev.kitsuke.pattern.PatternMesh;

/**
 * Watches a wrap as it goes, and may cancel it.
 */
@FunctionalInterface
public interface WrapListener {
    /** Listens and never cancels. */
    WrapListener NONE = (phase, fraction, pos, placedTri) -> true;

    /**
     * Called from the wrapping thread after each ring of growth and every few relaxation iterations.
     *
     * @param phase     what is going on, for a progress bar's text
     * @param fraction  how far the whole wrap is, in [0, 1]
     * @param pos       #V*3 current positions (do not keep or modify; copy to show)
     * @param placedTri #F the triangles placed so far (null once all are)
     * @return false to cancel the wrap
     */
    boolean progress(String phase, double fraction, float[] pos, boolean[] placedTri);

    /**
     * Called once, from the wrapping thread, when the pattern is meshed and before any triangle is
     * placed: the triangles that the positions given to {@link #progress} belong to (a view that
     * watches the growth draws the placed ones). Does nothing unless overridden.
     *
     * @param mesh the meshed pattern (read-only)
     */
    default void meshed(PatternMesh mesh) {
    }
}
