package dev.kitsuke.body;

/**
 * Exact, independent checks of cloth against the body, for quality figures: they use the body's
 * winding-number inside test and BVH-accelerated segment-triangle tests, never the tracker.
 * Array shapes: {@code pos} #n*3 packed xyz (metres), {@code edges} #E*2 vertex pairs.
 */
public final class BodyContacts {
    private BodyContacts() {
    }

    /**
     * Cloth vertices inside the body.
     *
     * @param body the body
     * @param pos  #n*3 positions
     * @param n    number of vertices
     * @return how many lie inside
     */
    public static int countInside(Body body, float[] pos, int n) {
        int count = 0;
        for (int i = 0; i < n; i++) {
            if (body.inside(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2])) count++;
        }
        return count;
    }

    /**
     * Cloth edges whose segment crosses (or touches) a body triangle.
     *
     * @param body  the body
     * @param pos   #n*3 positions
     * @param edges #E*2 vertex pairs
     * @param ne    number of edges
     * @return how many cross
     */
    public static int countCrossingEdges(Body body, float[] pos, int[] edges, int ne) {
        int count = 0;
        for (int e = 0; e < ne; e++) {
            int a = 3 * edges[2 * e], b = 3 * edges[2 * e + 1];
            if (body.segmentCrosses(pos[a], pos[a + 1], pos[a + 2], pos[b], pos[b + 1], pos[b + 2])) count++;
        }
        return count;
    }
}
