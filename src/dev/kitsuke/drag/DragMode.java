package dev.kitsuke.drag;

/** How a drag moves the cloth (PAPER.md Fig. 5 and Fig. 10). */
public enum DragMode {
    /** The paper's drag: the vector propagates over the whole garment, turned to follow the body surface (Fig. 10 left). */
    SURFACE,
    /** For comparison: propagation turned by the cloth's own vertex normals (Fig. 10 right; wrinkles disturb it). */
    CLOTH_SURFACE,
    /** For comparison: only the grabbed vertex moves; its neighbours follow through relaxation (Fig. 5). */
    VERTEX,
    /** For comparison: the whole cloth translates by the drag vector (Fig. 5). */
    RIGID;

    /**
     * @param name a scenario's mode name: {@code surface}, {@code cloth}, {@code vertex} or {@code rigid}
     * @return the mode, or null when the name is none of them
     */
    public static DragMode byName(String name) {
        switch (name) {
            case "surface": return SURFACE;
            case "cloth": return CLOTH_SURFACE;
            case "vertex": return VERTEX;
            case "rigid": return RIGID;
            default: return null;
        }
    }
}
