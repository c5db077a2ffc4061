package dev.kitsuke.pattern.io;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import dev.kitsuke.pattern.Stroke2D;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * Reads back the strokes and seams that {@link SvgPatternWriter} marks on its pieces: a stroke is a
 * {@code path class="stroke" data-order="k"} in the group of its piece (the group's {@code data-name}
 * names the piece); a seam is a {@code path class="seam"} whose {@code data-piece-a}, {@code data-edge-a},
 * {@code data-span-a} and the same for b, with {@code data-reversed}, give it whole (its path is only the
 * line drawn between the two spans). Any SVG may carry such marks; a damaged one is refused with its place.
 */
final class SvgMarkReader {
    /**
     * A mark path: its data attributes (without "data-"), the data-name of its group (or null), its points
     * in metres (y up, as the layout has them), and its place for messages.
     */
    record Mark(Map<String, String> data, String group, List<double[]> points, String where) {
    }

    private SvgMarkReader() {
    }

    /**
     * @param marks  the stroke marks, in document order
     * @param pieces the pieces read, in order
     * @param groups for each piece, the {@code data-name} of its group (null when it has none)
     * @return the strokes, each in its piece's frame
     */
    static List<Stroke2D> strokes(List<Mark> marks, List<Piece> pieces, List<String> groups) {
        Map<String, Integer> byName = index(groups);
        List<Stroke2D> out = new ArrayList<>();
        double[] q = new double[2];
        for (Mark m : marks) {
            Integer piece = m.group() == null ? null : byName.get(m.group());
            if (piece == null) throw new BadInputException(m.where(), "a stroke outside a piece's group (data-name)");
            int order = integer(m, "order", 1, Integer.MAX_VALUE);
            if (m.points().size() < 2) throw new BadInputException(m.where(), "a stroke needs at least 2 points");
            float[] xy = new float[2 * m.points().size()];
            for (int i = 0; i < m.points().size(); i++) {
                double[] p = m.points().get(i);
                pieces.get(piece).fromLayout(p[0], p[1], q);
                xy[2 * i] = (float) q[0];
                xy[2 * i + 1] = (float) q[1];
            }
            try {
                out.add(new Stroke2D(piece, xy, order));
            } catch (IllegalArgumentException e) {
                throw new BadInputException(m.where(), e.getMessage());
            }
        }
        return out;
    }

    /**
     * @param marks  the seam marks, in document order
     * @param pieces the pieces read, in order
     * @param groups for each piece, the {@code data-name} of its group (null when it has none)
     * @return the seams
     */
    static List<Seam> seams(List<Mark> marks, List<Piece> pieces, List<String> groups) {
        Map<String, Integer> byName = index(groups);
        List<Seam> out = new ArrayList<>();
        for (Mark m : marks) {
            int a = piece(m, "piece-a", byName), b = piece(m, "piece-b", byName);
            int ea = integer(m, "edge-a", 0, pieces.get(a).outline().size() - 1), eb = integer(m, "edge-b", 0, pieces.get(b).outline().size() - 1);
            double[] sa = span(m, "span-a"), sb = span(m, "span-b");
            String rev = m.data().get("reversed");
            if (!"true".equals(rev) && !"false".equals(rev)) throw new BadInputException(m.where(), "data-reversed must be true or false");
            try {
                out.add(new Seam(a, ea, sa[0], sa[1], b, eb, sb[0], sb[1], Boolean.parseBoolean(rev)));
            } catch (IllegalArgumentException e) {
                throw new BadInputException(m.where(), e.getMessage());
            }
        }
        return out;
    }

    /** The points of a mark's path: the start of its first edge, then the end of every edge. */
    static List<double[]> points(List<SvgPathBuilder.Subpath> subpaths, double[] affine) {
        List<double[]> out = new ArrayList<>();
        for (SvgPathBuilder.Subpath s : subpaths) {
            for (Edge e : s.edges) {
                Edge t = e.transformed(affine);
                if (out.isEmpty()) out.add(new double[] {t.x0(), t.y0()});
                out.add(new double[] {t.x1(), t.y1()});
            }
        }
        return out;
    }

    private static Map<String, Integer> index(List<String> groups) {
        Map<String, Integer> byName = new HashMap<>();
        for (int i = 0; i < groups.size(); i++) {
            if (groups.get(i) != null) byName.putIfAbsent(groups.get(i), i);
        }
        return byName;
    }

    private static int piece(Mark m, String key, Map<String, Integer> byName) {
        String name = m.data().get(key);
        Integer i = name == null ? null : byName.get(name);
        if (i == null) throw new BadInputException(m.where(), "data-" + key + (name == null ? " is missing" : " names no piece: \"" + name + "\""));
        return i;
    }

    private static int integer(Mark m, String key, int min, int max) {
        String v = m.data().get(key);
        try {
            int i = Integer.parseInt(v == null ? "" : v.strip());
            if (i >= min && i <= max) return i;
        } catch (NumberFormatException ignored) {
            // reported below
        }
        throw new BadInputException(m.where(), "data-" + key + " must be a whole number from " + min + " to " + max + ", got \""
                + (v == null ? "" : SvgTransforms.abbreviate(v)) + "\"");
    }

    private static double[] span(Mark m, String key) {
        String v = m.data().get(key);
        String[] t = v == null ? new String[0] : v.strip().split("\\s+");
        try {
            if (t.length == 2) {
                double a = Double.parseDouble(t[0]), b = Double.parseDouble(t[1]);
                if (0 <= a && a < b && b <= 1) return new double[] {a, b};
            }
        } catch (NumberFormatException ignored) {
            // reported below
        }
        throw new BadInputException(m.where(), "data-" + key + " must be two fractions of the edge, \"a0 a1\" with 0 <= a0 < a1 <= 1");
    }
}
