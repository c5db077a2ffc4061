package dev.kitsuke.pattern.io;

import dev.kitsuke.pattern.Pattern;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

/**
 * A pattern as an importer read it, with what ties each piece to the file: the element it came from
 * (an SVG path's {@code id}, a GarmentCode panel's name) and the affine map from the file's own
 * coordinates (SVG document user units, y down; GarmentCode panel coordinates, in the file's units) to
 * the piece's frame (metres, y up). Points drawn in file coordinates, such as a scenario's pattern
 * strokes, reach the piece through {@link #toPiece}. Immutable.
 * <p>
 * A map is 6 doubles, row-major 2x3 ({@code x' = m[0] x + m[1] y + m[2]}, {@code y' = m[3] x + m[4] y + m[5]}),
 * as {@link dev.kitsuke.pattern.Outline#transformed(double[])} takes.
 */
public final class ImportedPattern {
    private final Pattern pattern;
    private final List<String> sources;
    /** #pieces*6: the file-to-piece maps. */
    private final double[] toPiece;

    /**
     * @param pattern the pattern
     * @param sources per piece, the file element it came from, or null when there is none
     * @param maps    per piece, 6 doubles: the map from file coordinates to the piece frame (copied)
     * @throws IllegalArgumentException when the lists do not match the pieces or a map is singular or not finite
     */
    public ImportedPattern(Pattern pattern, List<String> sources, List<double[]> maps) {
        int n = pattern.pieces().size();
        if (sources.size() != n || maps.size() != n) {
            throw new IllegalArgumentException("need one source and one map per piece: " + n + " pieces, "
                    + sources.size() + " sources, " + maps.size() + " maps");
        }
        this.pattern = pattern;
        this.sources = Collections.unmodifiableList(new ArrayList<>(sources));
        this.toPiece = new double[6 * n];
        for (int i = 0; i < n; i++) {
            double[] m = maps.get(i);
            if (m.length != 6) throw new IllegalArgumentException("a map needs 6 numbers");
            for (double v : m) if (!Double.isFinite(v)) throw new IllegalArgumentException("a map must be finite");
            if (!(Math.abs(m[0] * m[4] - m[1] * m[3]) > 0)) throw new IllegalArgumentException("a map must be invertible");
            System.arraycopy(m, 0, toPiece, 6 * i, 6);
        }
    }

    /** @return the pattern */
    public Pattern pattern() {
        return pattern;
    }

    /**
     * @param piece a piece index
     * @return the id or name of the file element the piece came from, or null
     */
    public String source(int piece) {
        return sources.get(piece);
    }

    /**
     * @param piece a piece index
     * @param dest  6 doubles, receives the map from file coordinates to the piece frame
     * @return dest
     */
    public double[] fileToPiece(int piece, double[] dest) {
        System.arraycopy(toPiece, 6 * piece, dest, 0, 6);
        return dest;
    }

    /**
     * Maps a point in file coordinates into a piece's frame.
     *
     * @param piece a piece index
     * @param x     file x
     * @param y     file y
     * @param dest  2 doubles, receives the piece frame's x and y (metres)
     * @return dest
     */
    public double[] toPiece(int piece, double x, double y, double[] dest) {
        int o = 6 * piece;
        double px = toPiece[o] * x + toPiece[o + 1] * y + toPiece[o + 2];
        double py = toPiece[o + 3] * x + toPiece[o + 4] * y + toPiece[o + 5];
        dest[0] = px;
        dest[1] = py;
        return dest;
    }

    /**
     * Maps a point of a piece's frame back into file coordinates (the inverse of {@link #toPiece}).
     *
     * @param piece a piece index
     * @param x     piece x (metres)
     * @param y     piece y (metres)
     * @param dest  2 doubles, receives file x and y
     * @return dest
     */
    public double[] toFile(int piece, double x, double y, double[] dest) {
        int o = 6 * piece;
        double a = toPiece[o], b = toPiece[o + 1], d = toPiece[o + 3], e = toPiece[o + 4];
        double det = a * e - b * d, rx = x - toPiece[o + 2], ry = y - toPiece[o + 5];
        double fx = (e * rx - b * ry) / det, fy = (a * ry - d * rx) / det;
        dest[0] = fx;
        dest[1] = fy;
        return dest;
    }

    /** 2x3 product {@code a * b} (b applied first). */
    static double[] compose(double[] a, double[] b) {
        return new double[] {
            a[0] * b[0] + a[1] * b[3], a[0] * b[1] + a[1] * b[4], a[0] * b[2] + a[1] * b[5] + a[2],
            a[3] * b[0] + a[4] * b[3], a[3] * b[1] + a[4] * b[4], a[3] * b[2] + a[4] * b[5] + a[5]};
    }
}
