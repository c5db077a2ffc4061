package dev.kitsuke.wrap;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import dev.kitsuke.pattern.Stroke2D;
import java.util.ArrayDeque;
import java.util.List;
import java.util.Locale;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;

/**
 * Refuses stroke pairs that cannot give a sensible wrap, with a message that says which stroke and
 * why (PAPER.md A1; the paper is best effort, we check first).
 */
public final class StrokeCheck {
    /** Farthest a body stroke point may lie from the surface (metres). */
    public static final double MAX_OFF_BODY = 0.05;
    /** Farthest a pattern stroke point may lie outside its piece (metres). */
    public static final double MAX_OFF_PIECE = 0.005;
    /** Largest ratio of the two lengths of a stroke pair. */
    public static final double MAX_LENGTH_RATIO = 2.0;
    /**
     * A stroke runs up or down when the vertical part of the line from its first point to its last is at
     * least this fraction of the stroke's length (a straight stroke within 45 degrees of vertical).
     */
    public static final double VERTICAL = 0.7071;

    private static final GeometryFactory GEOMETRY = new GeometryFactory();

    private StrokeCheck() {
    }

    /**
     * Checks the pairing of the pattern's strokes with the body strokes.
     *
     * @param pattern     the pattern with its strokes (sorted by order number)
     * @param bodyStrokes the body strokes on the surface, in order
     * @param offBody     for each body stroke, the distance of each raw point to the surface (#Q), or null
     * @throws BadInputException naming the first fault found
     */
    public static void check(Pattern pattern, List<BodyStroke> bodyStrokes, List<float[]> offBody) {
        List<Stroke2D> strokes = pattern.strokes();
        if (strokes.isEmpty()) {
            throw new BadInputException("strokes", "none drawn: draw a stroke on the pattern and its partner on the body");
        }
        if (strokes.size() != bodyStrokes.size()) {
            throw new BadInputException("strokes", strokes.size() + " on the pattern but " + bodyStrokes.size() + " on the body: "
                    + unpaired(strokes.size(), bodyStrokes.size()));
        }
        for (int k = 0; k < strokes.size(); k++) {
            Stroke2D s = strokes.get(k);
            String name = "stroke " + (k + 1);
            if (s.piece() >= pattern.pieces().size()) throw new BadInputException(name, "lies on no piece");
            Piece piece = pattern.pieces().get(s.piece());
            Polygon outline = piece.outline().toPolygon(0.005, GEOMETRY);
            for (int i = 0; i < s.pointCount(); i++) {
                double d = outline.distance(GEOMETRY.createPoint(new Coordinate(s.x(i), s.y(i))));
                if (d > MAX_OFF_PIECE) {
                    throw new BadInputException(name, String.format(Locale.ROOT, "point %d lies %.1f cm outside piece '%s'",
                            i + 1, d * 100, piece.name()));
                }
            }
            if (offBody != null) {
                float[] off = offBody.get(k);
                for (int i = 0; i < off.length; i++) {
                    if (off[i] > MAX_OFF_BODY) {
                        throw new BadInputException(name, String.format(Locale.ROOT, "body point %d is %.1f cm from the body surface",
                                i + 1, off[i] * 100));
                    }
                }
            }
            double l2 = s.length(), l3 = bodyStrokes.get(k).length();
            double ratio = Math.max(l2, l3) / Math.max(Math.min(l2, l3), 1e-9);
            if (ratio > MAX_LENGTH_RATIO) {
                throw new BadInputException(name, String.format(Locale.ROOT,
                        "the body stroke (%.1f cm) and the pattern stroke (%.1f cm) differ %.1f times in length (at most %.0f)",
                        l3 * 100, l2 * 100, ratio, MAX_LENGTH_RATIO));
            }
            upsideDown(name, s, piece, bodyStrokes.get(k));
        }
        reachable(pattern);
    }

    /**
     * Refuses a pair drawn in opposite directions, one running down and the other up: the piece would go on
     * upside down (the pattern's up, as the editor shows the piece, and the body's +Y). A pair that does not
     * clearly run up or down on both sides (a stroke around the body, or along an arm held out) is not
     * checked.
     */
    private static void upsideDown(String name, Stroke2D s, Piece piece, BodyStroke body) {
        int last = s.pointCount() - 1;
        double dx = s.x(last) - s.x(0), dy = s.y(last) - s.y(0);
        // as the editor shows it: the piece's layout turns its frame
        double c = Math.cos(piece.rotation()), sn = Math.sin(piece.rotation());
        double up = sn * dx + c * dy;
        float[] b = body.samples();
        int n = b.length / 3 - 1;
        double by = b[3 * n + 1] - b[1];
        // measured against the strokes' own lengths: a loop (around a sleeve) or a curl runs neither way
        if (!(Math.abs(up) >= VERTICAL * s.length() && Math.abs(by) >= VERTICAL * body.length()) || up * by > 0) return;
        throw new BadInputException(name, String.format(Locale.ROOT,
                "runs %s on piece '%s' but %s the body, which would put the piece on upside down: draw one of them the other way",
                up < 0 ? "down" : "up", piece.name(), by < 0 ? "down" : "up"));
    }

    /** Every piece must have a stroke or a seam path to a piece that has one. */
    private static void reachable(Pattern pattern) {
        int n = pattern.pieces().size();
        boolean[] reached = new boolean[n];
        ArrayDeque<Integer> queue = new ArrayDeque<>();
        for (Stroke2D s : pattern.strokes()) {
            if (!reached[s.piece()]) {
                reached[s.piece()] = true;
                queue.add(s.piece());
            }
        }
        while (!queue.isEmpty()) {
            int p = queue.poll();
            for (Seam seam : pattern.seams()) {
                if (!seam.touches(p)) continue;
                int q = seam.pieceA() == p ? seam.pieceB() : seam.pieceA();
                if (!reached[q]) {
                    reached[q] = true;
                    queue.add(q);
                }
            }
        }
        for (int p = 0; p < n; p++) {
            if (!reached[p]) {
                throw new BadInputException("piece '" + pattern.pieces().get(p).name() + "'",
                        "has no stroke and no seam path to a piece with one: draw a stroke on it or sew it to the garment");
            }
        }
    }

    /**
     * @param onPattern how many strokes the pattern has
     * @param onBody    how many the body has (not the same)
     * @return which strokes of the side with more have no partner on the other, e.g. "body stroke 4 has no
     *         partner on the pattern"
     */
    static String unpaired(int onPattern, int onBody) {
        boolean bodyMore = onBody > onPattern;
        int from = Math.min(onPattern, onBody) + 1, to = Math.max(onPattern, onBody);
        String side = bodyMore ? "body" : "pattern";
        String which = from == to ? side + " stroke " + from + " has"
                : side + " strokes " + from + (to == from + 1 ? " and " : " to ") + to + " have";
        return which + " no partner on the " + (bodyMore ? "pattern" : "body");
    }
}
