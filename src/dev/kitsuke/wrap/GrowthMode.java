package dev.kitsuke.wrap;

/** How the garment grows from the triangles placed under the strokes (PAPER.md A1, Fig. 8). */
public enum GrowthMode {
    /**
     * The paper's choice (Fig. 8 left): each new triangle continues the placed cloth flat, unfolded
     * about the edge it shares with it, and the collision step only pushes it out of the body.
     */
    FROM_CLOTH,
    /**
     * Kept for comparison (Fig. 8 right, Fig. 9): each new vertex is dropped onto the body surface
     * next to the placed cloth, so parts grown separately fold over each other.
     */
    ALONG_BODY
}
