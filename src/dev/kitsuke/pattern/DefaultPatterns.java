package dev.kitsuke.pattern;

import java.util.ArrayList;
import java.util.List;

/**
 * Patterns Kitsuke makes itself. {@link #tshirt()} is a short-sleeved T-shirt sized for the default body
 * ({@code models/makehuman-default-apose.obj}, measured: chest 0.86 m round at y = 1.20 m, waist 0.69 m
 * at y = 1.03 m, neck base at y = 1.40 m, shoulder tips at x = +/-0.17 m, y = 1.36 m, underarms at
 * y = 1.22 m, upper arms 43 degrees out from vertical). Ease: 0.96 m round at the chest.
 * {@link #fittedTshirt()} is the same shirt with set-in shoulders that end on the body's shoulder tips.
 */
public final class DefaultPatterns {
    /** Half the width of front and back, metres. */
    static final double HALF_WIDTH = 0.24;
    /** Body height of the hem, metres: the piece frames' y = 0 lies at this height. */
    static final double HEM_Y = 0.92;
    /** Piece height of the underarm point. */
    static final double UNDERARM = 0.27;
    /**
     * Shoulder tip in piece coordinates: dropped 3 cm past the body's shoulder tips, so that the cloth
     * hangs over them instead of stretching across.
     */
    static final double SHOULDER_X = 0.20, SHOULDER_Y = 0.49;
    /** Shoulder tip of {@link #fittedTshirt()}: 1 cm past the body's, its seam tight over the shoulder. */
    static final double FITTED_SHOULDER_X = 0.18;
    /** Neck side point in piece coordinates. */
    static final double NECK_X = 0.07, NECK_Y = 0.53;
    /** Neckline depth below the neck side points: front and back. */
    static final double FRONT_DROP = 0.075, BACK_DROP = 0.02;
    /** Sleeve: cap top height, underarm height (the underside seam's length, about), hem narrowing. */
    static final double SLEEVE_TOP = 0.23, SLEEVE_UNDERARM = 0.12, SLEEVE_TAPER = 0.02;
    /** Sleeve cap top of {@link #fittedTshirt()}: lower, for its shorter armhole. */
    static final double FITTED_SLEEVE_TOP = 0.21;

    /** Piece indices of {@link #tshirt()}. */
    public static final int FRONT = 0, BACK = 1, LEFT_SLEEVE = 2, RIGHT_SLEEVE = 3;

    private DefaultPatterns() {
    }

    /**
     * The default T-shirt: front, back, left and right sleeve (left and right of the wearer), sewn at the
     * shoulders, the sides, the sleeve caps and the sleeve undersides (8 + 2 seams, all lengths within 1%),
     * with four strokes: 1 down the centre front, 2 down the centre back, 3 and 4 along the top of the left
     * and right sleeves (see {@link DefaultScene} for the body strokes they pair with).
     * <p>
     * Frames: x across, y up, metres. Front and back have y = 0 at the hem and x = 0 on the centre line;
     * the front's +x is the wearer's left, the back's +x the wearer's right (each seen from outside).
     * A sleeve has y = 0 at its hem and y along the arm toward the shoulder; its +x is the back for the left
     * sleeve and the front for the right sleeve. All outlines run counter-clockwise; no piece is flipped.
     * Front and back edges: 0 hem, 1 +x side, 2 +x armhole, 3 +x shoulder, 4 neckline, 5 -x shoulder,
     * 6 -x armhole, 7 -x side. Sleeve edges: 0 hem, 1 +x underside, 2 +x cap, 3 -x cap, 4 -x underside.
     *
     * @return the pattern
     */
    public static Pattern tshirt() {
        return tshirt(SHOULDER_X, SLEEVE_TOP);
    }

    /**
     * The T-shirt of {@link #tshirt()} with set-in shoulders: its shoulder seams end 1 cm past the body's
     * shoulder tips and its sleeve caps are lower, so that the cloth is stretched tight over the shoulders.
     * Pieces, edges, seams and strokes are those of {@link #tshirt()}.
     *
     * @return the pattern
     */
    public static Pattern fittedTshirt() {
        return tshirt(FITTED_SHOULDER_X, FITTED_SLEEVE_TOP);
    }

    private static Pattern tshirt(double shoulderX, double sleeveTop) {
        Outline front = body(FRONT_DROP, shoulderX), back = body(BACK_DROP, shoulderX);
        double armhole = front.edge(2).length();
        Outline sleeve = sleeve(armhole, sleeveTop);
        List<Piece> pieces = List.of(
                new Piece("front", front).withLayout(-0.27, 0, 0).withGrain(new Segment2D(0.12, 0.08, 0.12, 0.35)),
                new Piece("back", back).withLayout(0.27, 0, 0).withGrain(new Segment2D(0.12, 0.08, 0.12, 0.35)),
                new Piece("left sleeve", sleeve).withLayout(-0.22, -0.30, 0).withGrain(new Segment2D(0, 0.03, 0, 0.15)),
                new Piece("right sleeve", sleeve).withLayout(0.22, -0.30, 0).withGrain(new Segment2D(0, 0.03, 0, 0.15)));
        List<Seam> seams = new ArrayList<>();
        // sides and shoulders: the wearer's left is the front's +x and the back's -x
        seams.add(Seam.of(FRONT, 1, BACK, 7, true));
        seams.add(Seam.of(FRONT, 7, BACK, 1, true));
        seams.add(Seam.of(FRONT, 3, BACK, 5, true));
        seams.add(Seam.of(FRONT, 5, BACK, 3, true));
        // sleeve caps: left sleeve +x cap to the back, right sleeve +x cap to the front
        seams.add(Seam.of(FRONT, 2, LEFT_SLEEVE, 3, true));
        seams.add(Seam.of(BACK, 6, LEFT_SLEEVE, 2, true));
        seams.add(Seam.of(FRONT, 6, RIGHT_SLEEVE, 2, true));
        seams.add(Seam.of(BACK, 2, RIGHT_SLEEVE, 3, true));
        // sleeve undersides
        seams.add(Seam.of(LEFT_SLEEVE, 1, LEFT_SLEEVE, 4, true));
        seams.add(Seam.of(RIGHT_SLEEVE, 1, RIGHT_SLEEVE, 4, true));
        List<Stroke2D> strokes = List.of(
                new Stroke2D(FRONT, new float[] {0, 0.40f, 0, 0.22f, 0, 0.05f}, 1),
                new Stroke2D(BACK, new float[] {0, 0.42f, 0, 0.22f, 0, 0.05f}, 2),
                new Stroke2D(LEFT_SLEEVE, new float[] {0, 0.20f, 0, 0.11f, 0, 0.02f}, 3),
                new Stroke2D(RIGHT_SLEEVE, new float[] {0, 0.20f, 0, 0.11f, 0, 0.02f}, 4));
        return new Pattern(pieces, seams, strokes);
    }

    /** Skirt: waist and hem half-widths and length, metres (waist at body height {@link #SKIRT_WAIST_Y}). */
    static final double SKIRT_WAIST = 0.205, SKIRT_HEM = 0.30, SKIRT_LENGTH = 0.32;
    /** Body height of the skirt's waist, metres. */
    public static final double SKIRT_WAIST_Y = 1.01;

    /**
     * A sleeveless top: the T-shirt's front and back ({@link #tshirt()}, same frames and edges), sewn at
     * the sides and the shoulders, the armholes left open; strokes 1 down the centre front and 2 down the
     * centre back, as the T-shirt's.
     *
     * @return the pattern (pieces {@link #FRONT} and {@link #BACK})
     */
    public static Pattern sleevelessTop() {
        Pattern t = tshirt();
        List<Piece> pieces = t.pieces().subList(0, 2);
        List<Seam> seams = List.of(Seam.of(FRONT, 1, BACK, 7, true), Seam.of(FRONT, 7, BACK, 1, true),
                Seam.of(FRONT, 3, BACK, 5, true), Seam.of(FRONT, 5, BACK, 3, true));
        return new Pattern(pieces, seams, t.strokes().subList(0, 2));
    }

    /**
     * An A-line skirt for the default body: front and back, each a trapezoid {@value #SKIRT_LENGTH} m long,
     * 2 x {@value #SKIRT_WAIST} m wide at the waist (0.82 m round, the hips' girth with ease) and 2 x
     * {@value #SKIRT_HEM} m at the hem, sewn at both sides; strokes 1 down the centre front and 2 down the
     * centre back from the waist over the hips. Frames: y = 0 at the hem, x = 0 on the centre line; edges 0
     * hem, 1 +x side, 2 waist, 3 -x side.
     *
     * @return the pattern (front 0, back 1)
     */
    public static Pattern skirt() {
        double h = SKIRT_HEM, w = SKIRT_WAIST, l = SKIRT_LENGTH;
        Outline o = new Outline(List.of(Edge.line(-h, 0, h, 0), Edge.line(h, 0, w, l), Edge.line(w, l, -w, l), Edge.line(-w, l, -h, 0)));
        List<Piece> pieces = List.of(new Piece("skirt front", o).withLayout(-0.32, 0, 0),
                new Piece("skirt back", o).withLayout(0.32, 0, 0));
        List<Seam> seams = List.of(Seam.of(0, 1, 1, 3, true), Seam.of(0, 3, 1, 1, true));
        float top = (float) (l - 0.02), low = (float) (l - 0.16);
        List<Stroke2D> strokes = List.of(new Stroke2D(0, new float[] {0, top, 0, low}, 1),
                new Stroke2D(1, new float[] {0, top, 0, low}, 2));
        return new Pattern(pieces, seams, strokes);
    }

    /** Front or back: symmetric about x = 0, counter-clockwise from the hem's -x end. */
    private static Outline body(double neckDrop, double shoulderX) {
        double w = HALF_WIDTH;
        double nb = NECK_Y - neckDrop;
        List<Edge> e = new ArrayList<>();
        e.add(Edge.line(-w, 0, w, 0));
        e.add(Edge.line(w, 0, w, UNDERARM));
        // armhole: leaves the underarm inward, rises to the shoulder tip
        e.add(Edge.cubic(w, UNDERARM, w - 0.045, UNDERARM + 0.01, shoulderX, UNDERARM + 0.08, shoulderX, SHOULDER_Y));
        e.add(Edge.line(shoulderX, SHOULDER_Y, NECK_X, NECK_Y));
        // neckline, one curve through (0, nb), square to the centre line
        double k = 4.0 / 3 * (nb - NECK_Y);
        e.add(Edge.cubic(NECK_X, NECK_Y, NECK_X, NECK_Y + k, -NECK_X, NECK_Y + k, -NECK_X, NECK_Y));
        e.add(Edge.line(-NECK_X, NECK_Y, -shoulderX, SHOULDER_Y));
        e.add(Edge.cubic(-shoulderX, SHOULDER_Y, -shoulderX, UNDERARM + 0.08, -w + 0.045, UNDERARM + 0.01, -w, UNDERARM));
        e.add(Edge.line(-w, UNDERARM, -w, 0));
        return new Outline(e);
    }

    /** A sleeve whose cap halves are as long as the armhole (bisection on the underarm half-width b). */
    private static Outline sleeve(double armhole, double top) {
        double lo = 0.05, hi = 0.40;
        for (int it = 0; it < 60; it++) {
            double b = 0.5 * (lo + hi);
            if (cap(b, top).length() < armhole) lo = b; else hi = b;
        }
        double b = 0.5 * (lo + hi), a = b - SLEEVE_TAPER;
        Edge capPlus = cap(b, top);
        List<Edge> e = new ArrayList<>();
        e.add(Edge.line(-a, 0, a, 0));
        e.add(Edge.line(a, 0, b, SLEEVE_UNDERARM));
        e.add(capPlus);
        e.add(capPlus.transformed(new double[] {-1, 0, 0, 0, 1, 0}).reversed());
        e.add(Edge.line(-b, SLEEVE_UNDERARM, -a, 0));
        return new Outline(e);
    }

    /** The +x cap half, from the underarm point (b, underarm) to the cap top (0, top), level at the top. */
    private static Edge cap(double b, double top) {
        double h = top - SLEEVE_UNDERARM;
        return Edge.cubic(b, SLEEVE_UNDERARM, 0.75 * b, SLEEVE_UNDERARM + 0.2 * h, 0.4 * b, top, 0, top);
    }
}
