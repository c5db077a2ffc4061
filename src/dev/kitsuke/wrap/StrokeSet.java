package dev.kitsuke.wrap;

import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * The strokes drawn in the 3D view, in drawing order, each numbered on its own surface (PAPER.md
 * Technique 1): body strokes 1, 2, 3, ... pair with the pattern's (or the cloth's) strokes of the same
 * number. Immutable: every edit returns a new set, so a view can keep the old one for undo.
 * <p>
 * Numbering follows the pattern's strokes: a removed stroke leaves a gap (the others keep their
 * numbers, so pairs do not shift silently), a new stroke takes the lowest number free on its surface
 * (so a stroke deleted and drawn again gets its number back, and pairs as before), and
 * {@link #withRenumbered()} closes the gaps.
 */
public final class StrokeSet {
    /** No strokes. */
    public static final StrokeSet EMPTY = new StrokeSet(List.of());

    private final List<SurfaceStroke> strokes;

    private StrokeSet(List<SurfaceStroke> strokes) {
        this.strokes = List.copyOf(strokes);
    }

    /**
     * Body strokes numbered 1, 2, 3, ... in list order.
     *
     * @param bodyStrokes #P*3 points on the body each, stroke k + 1 at index k
     * @return the set
     */
    public static StrokeSet ofBody(List<float[]> bodyStrokes) {
        List<SurfaceStroke> s = new ArrayList<>();
        for (int i = 0; i < bodyStrokes.size(); i++) s.add(SurfaceStroke.onBody(bodyStrokes.get(i), i + 1));
        return new StrokeSet(s);
    }

    /**
     * A set of strokes as they were, numbers and gaps included (a saved project's).
     *
     * @param strokes the strokes in drawing order
     * @return the set
     */
    public static StrokeSet of(List<SurfaceStroke> strokes) {
        return new StrokeSet(strokes);
    }

    /** @return the strokes in drawing order (unmodifiable) */
    public List<SurfaceStroke> strokes() {
        return strokes;
    }

    /** @return how many strokes there are, on both surfaces */
    public int size() {
        return strokes.size();
    }

    /**
     * @param surface a surface
     * @return how many strokes lie on it
     */
    public int count(Surface surface) {
        int n = 0;
        for (SurfaceStroke s : strokes) if (s.surface() == surface) n++;
        return n;
    }

    /**
     * @param surface a surface
     * @return the number the next stroke on it gets: the lowest that no stroke on it has
     */
    public int nextNumber(Surface surface) {
        return dev.kitsuke.pattern.Pattern.lowestFreeNumber(strokes.stream().filter(s -> s.surface() == surface).mapToInt(SurfaceStroke::order).toArray());
    }

    /**
     * Appends a body stroke, numbered {@link #nextNumber}.
     *
     * @param points #P*3 points on the body, P &gt;= 2
     * @return the new set
     */
    public StrokeSet withBodyStroke(float[] points) {
        return with(SurfaceStroke.onBody(points, nextNumber(Surface.BODY)));
    }

    /**
     * Appends a cloth stroke, numbered {@link #nextNumber}.
     *
     * @param points    #P*3 points on the cloth
     * @param clothTri  #P cloth triangles under them
     * @param clothBary #P*2 their barycentrics
     * @return the new set
     */
    public StrokeSet withClothStroke(float[] points, int[] clothTri, float[] clothBary) {
        return with(SurfaceStroke.onCloth(points, clothTri, clothBary, nextNumber(Surface.CLOTH)));
    }

    private StrokeSet with(SurfaceStroke s) {
        List<SurfaceStroke> k = new ArrayList<>(strokes);
        k.add(s);
        return new StrokeSet(k);
    }

    /**
     * Removes a stroke; the others keep their numbers (the next stroke added on its surface takes its number).
     *
     * @param i index in {@link #strokes()}
     * @return the new set
     */
    public StrokeSet withRemoved(int i) {
        List<SurfaceStroke> k = new ArrayList<>(strokes);
        k.remove(i);
        return new StrokeSet(k);
    }

    /**
     * @param surface the surface to clear
     * @return the set without the strokes on that surface
     */
    public StrokeSet without(Surface surface) {
        List<SurfaceStroke> k = new ArrayList<>();
        for (SurfaceStroke s : strokes) if (s.surface() != surface) k.add(s);
        return new StrokeSet(k);
    }

    /**
     * Closes the gaps: on each surface, the strokes keep their order by number (ties by drawing
     * order) and are numbered 1, 2, 3, ...
     *
     * @return the new set
     */
    public StrokeSet withRenumbered() {
        List<SurfaceStroke> k = new ArrayList<>(strokes);
        for (Surface surface : Surface.values()) {
            List<Integer> at = sortedIndices(surface);
            for (int r = 0; r < at.size(); r++) k.set(at.get(r), strokes.get(at.get(r)).withOrder(r + 1));
        }
        return new StrokeSet(k);
    }

    /**
     * Gives stroke i the number n on its surface: the strokes between its old place and n move up or
     * down by one, and the surface is numbered 1, 2, 3, ... without gaps.
     *
     * @param i index in {@link #strokes()}
     * @param n the new number, 1 to the count of strokes on its surface
     * @return the new set
     * @throws IllegalArgumentException when n is out of that range
     */
    public StrokeSet withNumber(int i, int n) {
        SurfaceStroke moved = strokes.get(i);
        List<Integer> at = sortedIndices(moved.surface());
        if (n < 1 || n > at.size()) throw new IllegalArgumentException("stroke number must lie in 1.." + at.size() + ", not " + n);
        at.remove(Integer.valueOf(i));
        at.add(n - 1, i);
        List<SurfaceStroke> k = new ArrayList<>(strokes);
        for (int r = 0; r < at.size(); r++) k.set(at.get(r), strokes.get(at.get(r)).withOrder(r + 1));
        return new StrokeSet(k);
    }

    /** Indices of the strokes on a surface, by number, then by drawing order. */
    private List<Integer> sortedIndices(Surface surface) {
        List<Integer> at = new ArrayList<>();
        for (int j = 0; j < strokes.size(); j++) if (strokes.get(j).surface() == surface) at.add(j);
        at.sort(Comparator.comparingInt((Integer j) -> strokes.get(j).order()).thenComparingInt(j -> j));
        return at;
    }

    /**
     * @param surface a surface
     * @return its strokes sorted by number (pair k is the k-th)
     */
    public List<SurfaceStroke> sorted(Surface surface) {
        List<SurfaceStroke> out = new ArrayList<>();
        for (int j : sortedIndices(surface)) out.add(strokes.get(j));
        return out;
    }

    /** @return the body strokes' points sorted by number, as a {@link WrapRequest} takes them */
    public List<float[]> bodyPoints() {
        List<float[]> out = new ArrayList<>();
        for (SurfaceStroke s : sorted(Surface.BODY)) out.add(s.points());
        return out;
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof StrokeSet s && s.strokes.equals(strokes);
    }

    @Override
    public int hashCode() {
        return strokes.hashCode();
    }
}
