package dev.kitsuke.wrap;

/** How the garment grows from the triangles placed under the strokes (PAPER.md A1, Fig. 8). */
public enum GrowthMode {
    /**
     * The paper's choice (Fig. 8 left): each new triangle continues the placed cloth flat, unfolded
     * about the edge it shares with it, and the collision step only pushes it out of the body. On our
     * bodies the flat sheets stand off the sides and the arms and meet in the air, leaving tangles at
     * the seams that relaxation does not undo; see README, "How Wrap grows a garment".
     */
    FROM_CLOTH,
    /**
     * Fig. 8 right: each new triangle is unfolded the same way, then its new vertex is dropped onto
     * the body surface (at the wrap's clearance). Parts grown separately fold over each other where
     * they meet (Fig. 9); the wrap avoids that by growing each piece on its own with its seams cut
     * open and sewing them afterwards, and by growing at a clearance that takes up the garment's ease.
     * The default.
     */
    ALONG_BODY
}
