package dev.kitsuke.drag;

/** How pins act on a drag (PAPER.md A2.4, Fig. 11). Pinned vertices never move in either. */
public enum PinMode {
    /**
     * The paper's pins: the drag vector at vertex v is scaled by min(1, p(v) / p(g)), with p the path
     * distance to the nearest pin and g the grabbed vertex, and never by more than at v's parent in the
     * dependency tree; propagation does not pass through pins, so a row of pins, even with gaps, bounds the
     * region a drag affects (Fig. 11 bottom, Fig. 6 last example).
     */
    ATTENUATED,
    /** For comparison: pinned vertices are only held; propagation ignores them (Fig. 11 top, "naive approach"). */
    NAIVE
}
