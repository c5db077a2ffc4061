package dev.kitsuke.mesh;

import dev.kitsuke.io.BadInputException;
import java.util.Locale;

/**
 * The length unit of a body file's coordinates. Inside Kitsuke everything is in metres; a body
 * read in another unit is scaled by {@link #metres()} on loading. {@link #AUTO} picks the unit from
 * the body's height (a human is 1 to 2.2 m tall).
 */
public enum LengthUnit {
    /** Metres. */
    M(1.0),
    /** Decimetres. */
    DM(0.1),
    /** Centimetres. */
    CM(0.01),
    /** Millimetres. */
    MM(0.001),
    /** Detect from the body's height. */
    AUTO(Double.NaN);

    /** Shortest plausible human height, metres: {@link #detect} looks for a unit giving this to {@link #MAX_HEIGHT}. */
    public static final double MIN_HEIGHT = 1.0;
    /** Tallest plausible human height, metres. */
    public static final double MAX_HEIGHT = 2.2;

    /** Heights under this, metres, are no person's (checked by {@link #heightFault}). */
    public static final double NO_PERSON_BELOW = 0.3;
    /** Heights over this, metres, are no person's. */
    public static final double NO_PERSON_ABOVE = 3.0;

    private static final double TYPICAL_HEIGHT = 1.7;

    private final double metres;

    LengthUnit(double metres) {
        this.metres = metres;
    }

    /**
     * @return metres per unit; NaN for {@link #AUTO}
     */
    public double metres() {
        return metres;
    }

    /** @return the lower-case symbol: {@code m}, {@code dm}, {@code cm}, {@code mm} or {@code auto} */
    public String symbol() {
        return name().toLowerCase(Locale.ROOT);
    }

    /**
     * Parses a symbol as written in scenarios and on the command line.
     *
     * @param symbol {@code m}, {@code dm}, {@code cm}, {@code mm} or {@code auto} (any case)
     * @param where  what to name in the message when the symbol is unknown
     * @return the unit
     * @throws BadInputException when the symbol is none of those
     */
    public static LengthUnit parse(String symbol, String where) {
        for (LengthUnit u : values()) {
            if (u.symbol().equalsIgnoreCase(symbol.trim())) return u;
        }
        throw new BadInputException(where, "unknown length unit '" + symbol + "' (use m, dm, cm, mm or auto)");
    }

    /**
     * The one check of a body's height in the units given, for every command and the window: outside
     * {@link #NO_PERSON_BELOW} to {@link #NO_PERSON_ABOVE} the units must be wrong (the strokes could not fit).
     *
     * @param metres the body's height in metres, as read in this unit
     * @return null when the height is within, else why not:
     *         {@code the body is 0.00174 m tall read in mm: no person is under 0.3 m or over 3.0 m}
     */
    public String heightFault(double metres) {
        if (metres >= NO_PERSON_BELOW && metres <= NO_PERSON_ABOVE) return null;
        return String.format(Locale.ROOT, "the body is %.3g m tall read in %s: no person is under %.1f m or over %.1f m",
                metres, symbol(), NO_PERSON_BELOW, NO_PERSON_ABOVE);
    }

    /**
     * Refuses a body whose height ({@link #heightFault}) says its units are wrong.
     *
     * @param metres the body's height in metres, as read in this unit
     * @param where  what to name: the option or field that gave the unit, or the file for a detected one
     * @param file   the body file, named in the hint
     * @throws BadInputException when the height is no person's
     */
    public void checkHeight(double metres, String where, String file) {
        String fault = heightFault(metres);
        if (fault != null) throw new BadInputException(where, fault + " (is " + file + " in other units?)");
    }

    /**
     * The body's height in its own units: the largest extent of its bounds (a body stands along +Y,
     * but a lying one still gives its height this way).
     *
     * @param mesh the body
     * @return the height, in the file's units
     */
    public static double height(TriMesh mesh) {
        float[] b = mesh.bounds(new float[6]);
        return Math.max(b[3] - b[0], Math.max(b[4] - b[1], b[5] - b[2]));
    }

    /**
     * Detects the unit from the height: the unit in which the body is 1 to 2.2 m tall, else the one
     * that brings it nearest (in ratio) to a typical 1.7 m.
     *
     * @param mesh the body, in unknown units
     * @return {@link #M}, {@link #DM}, {@link #CM} or {@link #MM}, never {@link #AUTO}
     */
    public static LengthUnit detect(TriMesh mesh) {
        double h = height(mesh);
        LengthUnit best = M;
        double bestErr = Double.POSITIVE_INFINITY;
        for (LengthUnit u : new LengthUnit[] {M, DM, CM, MM}) {
            double hm = h * u.metres;
            if (hm >= MIN_HEIGHT && hm <= MAX_HEIGHT) return u;
            double err = Math.abs(Math.log(hm / TYPICAL_HEIGHT));
            if (hm > 0 && err < bestErr) {
                bestErr = err;
                best = u;
            }
        }
        return best;
    }
}
