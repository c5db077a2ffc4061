package dev.kitsuke.pattern;

import dev.kitsuke.io.BadInputException;
import java.util.Locale;
import java.util.Optional;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Polygon;
import org.locationtech.jts.operation.valid.IsSimpleOp;
import org.locationtech.jts.operation.valid.IsValidOp;
import org.locationtech.jts.operation.valid.TopologyValidationError;

/**
 * Tells whether an outline can be a piece: its loop must not cross or touch itself and must enclose a
 * positive area. Curves are checked on a fine polyline (32 segments per curve, at most 1 mm long).
 */
public final class OutlineValidator {
    /** Smallest area a piece may have, square metres (1 mm^2). */
    public static final double MIN_AREA = 1e-6;
    /**
     * Longest perimeter a piece may have, metres: far beyond any garment, and the check itself walks the
     * outline in millimetre steps (a damaged file's 10^7 m edge would need 10^10 of them).
     */
    public static final double MAX_PERIMETER = 100;
    private static final double CHECK_SEGMENT = 1e-3;
    private static final GeometryFactory FACTORY = new GeometryFactory();

    private OutlineValidator() {
    }

    /**
     * What is wrong with an outline.
     *
     * @param what    in a few words, without a place ("outline crosses itself")
     * @param located whether one place is at fault
     * @param x       that place, metres, in the outline's frame (0 when not located)
     * @param y       that place, metres
     */
    public record Problem(String what, boolean located, double x, double y) {
        /** @return the problem in one line, the place in metres */
        public String inMetres() {
            return located ? String.format(Locale.ROOT, "%s near (%.4f, %.4f) m", what, x, y) : what;
        }
    }

    /**
     * @param outline the outline
     * @return what is wrong with it, in a few words, or empty when it is valid
     */
    public static Optional<String> problem(Outline outline) {
        return find(outline).map(Problem::inMetres);
    }

    /**
     * @param outline the outline
     * @return what is wrong with it and where, or empty when it is valid
     */
    public static Optional<Problem> find(Outline outline) {
        double perimeter = outline.perimeter();
        if (!(perimeter <= MAX_PERIMETER)) {
            String around = Double.isFinite(perimeter) ? String.format(Locale.ROOT, "%.3g m around", perimeter) : "too large to measure";
            return Optional.of(new Problem(String.format(Locale.ROOT, "outline is %s, more than %.0f m around: check the coordinates and units",
                    around, MAX_PERIMETER), false, 0, 0));
        }
        double[] xy = outline.densify(CHECK_SEGMENT, 32);
        if (xy.length < 6) return Optional.of(new Problem("outline has fewer than 3 distinct points", false, 0, 0));
        Polygon poly = Outline.ring(xy, FACTORY);
        IsSimpleOp simple = new IsSimpleOp(poly.getExteriorRing());
        if (!simple.isSimple()) {
            var c = simple.getNonSimpleLocation();
            return Optional.of(new Problem("outline crosses itself", true, c.x, c.y));
        }
        IsValidOp valid = new IsValidOp(poly);
        if (!valid.isValid()) {
            TopologyValidationError e = valid.getValidationError();
            var c = e.getCoordinate();
            return Optional.of(new Problem("outline is invalid (" + e.getMessage().toLowerCase(Locale.ROOT) + ")", true, c.x, c.y));
        }
        if (outline.area() < MIN_AREA) return Optional.of(new Problem("outline has zero area", false, 0, 0));
        return Optional.empty();
    }

    /**
     * @param outline the outline
     * @return true when {@link #problem(Outline)} finds nothing
     */
    public static boolean isValid(Outline outline) {
        return problem(outline).isEmpty();
    }

    /**
     * @param outline the outline
     * @param where   what to name in the message, for example the piece's name
     * @throws BadInputException when the outline is invalid
     */
    public static void require(Outline outline, String where) {
        Optional<String> p = problem(outline);
        if (p.isPresent()) throw new BadInputException(where, p.get());
    }
}
