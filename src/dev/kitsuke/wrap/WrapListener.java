package dev.kitsuke.wrap;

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
}
