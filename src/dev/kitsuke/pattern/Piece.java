package dev.kitsuke.pattern;

import java.util.Objects;
import java.util.Optional;

/**
 * A garment piece: a name, a closed outline in the piece's own frame (metres), its placement in the
 * editor layout (rotation about the frame's origin, then translation), which side is the front (outer)
 * one, and optional cut-on-fold line, grain line and 3D placement.
 * <p>
 * Unflipped, the front side of the piece faces the viewer of the editor (+z out of the layout plane);
 * flipped, it faces away. Flipping changes no coordinate. Immutable; the {@code with...} methods
 * return new pieces.
 */
public final class Piece {
    private final String name;
    private final Outline outline;
    private final double tx, ty, rotation;
    private final boolean flipped;
    private final Segment2D fold, grain;
    private final Placement3D placement3d;

    /**
     * @param name        the piece's name (not empty)
     * @param outline     the closed outline
     * @param tx          layout translation x, metres
     * @param ty          layout translation y, metres
     * @param rotation    layout rotation, radians counter-clockwise
     * @param flipped     true when the front side faces away from the editor's viewer
     * @param fold        the cut-on-fold line, or null
     * @param grain       the grain line, or null
     * @param placement3d the 3D placement, or null
     */
    public Piece(String name, Outline outline, double tx, double ty, double rotation, boolean flipped,
                 Segment2D fold, Segment2D grain, Placement3D placement3d) {
        if (name == null || name.isEmpty()) throw new IllegalArgumentException("a piece needs a name");
        if (!(Double.isFinite(tx) && Double.isFinite(ty) && Double.isFinite(rotation))) {
            throw new IllegalArgumentException("layout placement must be finite");
        }
        this.name = name;
        this.outline = Objects.requireNonNull(outline, "outline");
        this.tx = tx;
        this.ty = ty;
        this.rotation = rotation;
        this.flipped = flipped;
        this.fold = fold;
        this.grain = grain;
        this.placement3d = placement3d;
    }

    /**
     * An unflipped piece at the layout origin, with no fold, grain or 3D placement.
     *
     * @param name    the name
     * @param outline the outline
     */
    public Piece(String name, Outline outline) {
        this(name, outline, 0, 0, 0, false, null, null, null);
    }

    /** @return the name */
    public String name() { return name; }
    /** @return the outline in the piece's frame */
    public Outline outline() { return outline; }
    /** @return layout translation x, metres */
    public double tx() { return tx; }
    /** @return layout translation y, metres */
    public double ty() { return ty; }
    /** @return layout rotation, radians counter-clockwise */
    public double rotation() { return rotation; }
    /** @return true when the front (outer) side faces away from the editor's viewer */
    public boolean flipped() { return flipped; }
    /** @return the cut-on-fold line, if any */
    public Optional<Segment2D> fold() { return Optional.ofNullable(fold); }
    /** @return the grain line, if any */
    public Optional<Segment2D> grain() { return Optional.ofNullable(grain); }
    /** @return the 3D placement, if any */
    public Optional<Placement3D> placement3d() { return Optional.ofNullable(placement3d); }

    /**
     * Maps a point of the piece's frame into the editor layout.
     *
     * @param x    piece x
     * @param y    piece y
     * @param dest 2 doubles, receives layout x and y
     * @return dest
     */
    public double[] toLayout(double x, double y, double[] dest) {
        double c = Math.cos(rotation), s = Math.sin(rotation);
        dest[0] = c * x - s * y + tx;
        dest[1] = s * x + c * y + ty;
        return dest;
    }

    /**
     * Maps a layout point into the piece's frame (the inverse of {@link #toLayout}).
     *
     * @param x    layout x
     * @param y    layout y
     * @param dest 2 doubles, receives piece x and y
     * @return dest
     */
    public double[] fromLayout(double x, double y, double[] dest) {
        double c = Math.cos(rotation), s = Math.sin(rotation);
        double dx = x - tx, dy = y - ty;
        dest[0] = c * dx + s * dy;
        dest[1] = -s * dx + c * dy;
        return dest;
    }

    /**
     * @param n the new name
     * @return this piece renamed
     */
    public Piece withName(String n) { return new Piece(n, outline, tx, ty, rotation, flipped, fold, grain, placement3d); }

    /**
     * @param o the new outline
     * @return this piece with another outline
     */
    public Piece withOutline(Outline o) { return new Piece(name, o, tx, ty, rotation, flipped, fold, grain, placement3d); }

    /**
     * @param x   layout translation x
     * @param y   layout translation y
     * @param rot layout rotation, radians
     * @return this piece placed elsewhere in the layout
     */
    public Piece withLayout(double x, double y, double rot) { return new Piece(name, outline, x, y, rot, flipped, fold, grain, placement3d); }

    /**
     * @param f the new flipped flag
     * @return this piece with its front on the given side
     */
    public Piece withFlipped(boolean f) { return new Piece(name, outline, tx, ty, rotation, f, fold, grain, placement3d); }

    /**
     * @param f the cut-on-fold line, or null for none
     * @return this piece with another fold line
     */
    public Piece withFold(Segment2D f) { return new Piece(name, outline, tx, ty, rotation, flipped, f, grain, placement3d); }

    /**
     * @param g the grain line, or null for none
     * @return this piece with another grain line
     */
    public Piece withGrain(Segment2D g) { return new Piece(name, outline, tx, ty, rotation, flipped, fold, g, placement3d); }

    /**
     * @param p the 3D placement, or null for none
     * @return this piece with another 3D placement
     */
    public Piece withPlacement3d(Placement3D p) { return new Piece(name, outline, tx, ty, rotation, flipped, fold, grain, p); }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof Piece)) return false;
        Piece p = (Piece) o;
        return name.equals(p.name) && outline.equals(p.outline) && tx == p.tx && ty == p.ty && rotation == p.rotation
                && flipped == p.flipped && Objects.equals(fold, p.fold) && Objects.equals(grain, p.grain)
                && Objects.equals(placement3d, p.placement3d);
    }

    @Override
    public int hashCode() {
        return Objects.hash(name, outline, tx, ty, rotation, flipped, fold, grain, placement3d);
    }

    @Override
    public String toString() {
        return "Piece[" + name + ", " + outline.size() + " edges" + (flipped ? ", flipped" : "") + "]";
    }
}
