package dev.kitsuke.pattern;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * A garment pattern: pieces, the seams between their edges and the correspondence strokes drawn on
 * them. An immutable value: every edit returns a new pattern, so an undo history can keep old ones.
 * Seams and strokes refer to pieces (and edges) by index; the constructor checks the references.
 */
public final class Pattern {
    private final List<Piece> pieces;
    private final List<Seam> seams;
    private final List<Stroke2D> strokes;

    /**
     * @param pieces  the pieces
     * @param seams   seams between edges of these pieces
     * @param strokes strokes on these pieces
     * @throws IllegalArgumentException when a seam or stroke refers to a missing piece or edge
     */
    public Pattern(List<Piece> pieces, List<Seam> seams, List<Stroke2D> strokes) {
        this.pieces = List.copyOf(pieces);
        this.seams = List.copyOf(seams);
        this.strokes = List.copyOf(strokes);
        for (int i = 0; i < this.seams.size(); i++) {
            Seam s = this.seams.get(i);
            checkEdge(i, s.pieceA(), s.edgeA());
            checkEdge(i, s.pieceB(), s.edgeB());
        }
        for (Stroke2D s : this.strokes) {
            if (s.piece() >= this.pieces.size()) throw new IllegalArgumentException("stroke " + s.order() + " refers to missing piece " + s.piece());
        }
    }

    private void checkEdge(int seam, int piece, int edge) {
        if (piece >= pieces.size()) throw new IllegalArgumentException("seam " + seam + " refers to missing piece " + piece);
        if (edge >= pieces.get(piece).outline().size()) {
            throw new IllegalArgumentException("seam " + seam + " refers to missing edge " + edge + " of piece '" + pieces.get(piece).name() + "'");
        }
    }

    /**
     * A pattern of pieces alone.
     *
     * @param pieces the pieces
     */
    public Pattern(List<Piece> pieces) {
        this(pieces, List.of(), List.of());
    }

    /** @return the pieces (unmodifiable) */
    public List<Piece> pieces() { return pieces; }
    /** @return the seams (unmodifiable) */
    public List<Seam> seams() { return seams; }
    /** @return the strokes (unmodifiable), in list order; {@link Stroke2D#order()} gives the pairing */
    public List<Stroke2D> strokes() { return strokes; }

    /**
     * @param name a piece name
     * @return the index of the first piece of that name, or -1
     */
    public int indexOf(String name) {
        for (int i = 0; i < pieces.size(); i++) if (pieces.get(i).name().equals(name)) return i;
        return -1;
    }

    /**
     * @param p the new pieces (seams and strokes must still refer to valid indices)
     * @return the pattern with these pieces
     */
    public Pattern withPieces(List<Piece> p) { return new Pattern(p, seams, strokes); }

    /**
     * @param s the new seams
     * @return the pattern with these seams
     */
    public Pattern withSeams(List<Seam> s) { return new Pattern(pieces, s, strokes); }

    /**
     * @param s the new strokes
     * @return the pattern with these strokes
     */
    public Pattern withStrokes(List<Stroke2D> s) { return new Pattern(pieces, seams, s); }

    /**
     * @param i     piece index
     * @param piece the replacement
     * @return the pattern with piece i replaced (seams keep their edge indices: keep the edge count, or fix them)
     */
    public Pattern withPiece(int i, Piece piece) {
        List<Piece> p = new ArrayList<>(pieces);
        p.set(i, piece);
        return new Pattern(p, seams, strokes);
    }

    /**
     * @param piece a new piece
     * @return the pattern with the piece appended
     */
    public Pattern withPieceAdded(Piece piece) {
        List<Piece> p = new ArrayList<>(pieces);
        p.add(piece);
        return new Pattern(p, seams, strokes);
    }

    /**
     * Removes a piece with its seams and strokes; later pieces shift down by one.
     *
     * @param i piece index
     * @return the new pattern
     */
    public Pattern withPieceRemoved(int i) {
        List<Piece> p = new ArrayList<>(pieces);
        p.remove(i);
        List<Seam> s = new ArrayList<>();
        for (Seam m : seams) {
            if (m.touches(i)) continue;
            s.add(new Seam(shift(m.pieceA(), i), m.edgeA(), m.a0(), m.a1(), shift(m.pieceB(), i), m.edgeB(), m.b0(), m.b1(), m.reversed()));
        }
        List<Stroke2D> k = new ArrayList<>();
        for (Stroke2D t : strokes) if (t.piece() != i) k.add(t.withPiece(shift(t.piece(), i)));
        return new Pattern(p, s, k);
    }

    private static int shift(int index, int removed) {
        return index > removed ? index - 1 : index;
    }

    /**
     * @param seam a new seam
     * @return the pattern with the seam appended
     */
    public Pattern withSeamAdded(Seam seam) {
        List<Seam> s = new ArrayList<>(seams);
        s.add(seam);
        return new Pattern(pieces, s, strokes);
    }

    /**
     * @param i seam index
     * @return the pattern without seam i
     */
    public Pattern withSeamRemoved(int i) {
        List<Seam> s = new ArrayList<>(seams);
        s.remove(i);
        return new Pattern(pieces, s, strokes);
    }

    /**
     * @return the number the next stroke gets: the lowest that no stroke has (a stroke deleted and drawn
     *         again gets its number back)
     */
    public int nextStrokeNumber() {
        return lowestFreeNumber(strokes.stream().mapToInt(Stroke2D::order).toArray());
    }

    /**
     * @param numbers stroke numbers in use (on one surface, or the pattern's)
     * @return the lowest number from 1 up that is not among them
     */
    public static int lowestFreeNumber(int[] numbers) {
        java.util.BitSet used = new java.util.BitSet();
        // only numbers up to one past the count can be the lowest free one
        for (int n : numbers) if (n > 0 && n <= numbers.length + 1) used.set(n);
        return used.nextClearBit(1);
    }

    /**
     * Appends a stroke numbered {@link #nextStrokeNumber()}.
     *
     * @param piece  piece index
     * @param points #P*2 packed xy in the piece's frame
     * @return the new pattern
     */
    public Pattern withStrokeAdded(int piece, float[] points) {
        List<Stroke2D> k = new ArrayList<>(strokes);
        k.add(new Stroke2D(piece, points, nextStrokeNumber()));
        return new Pattern(pieces, seams, k);
    }

    /**
     * Removes a stroke; the others keep their numbers (the next stroke added takes its number; see also
     * {@link #withStrokesRenumbered()}).
     *
     * @param i index in {@link #strokes()}
     * @return the new pattern
     */
    public Pattern withStrokeRemoved(int i) {
        List<Stroke2D> k = new ArrayList<>(strokes);
        k.remove(i);
        return new Pattern(pieces, seams, k);
    }

    /**
     * Gives stroke i the number n: the strokes are sorted by number, stroke i is put at place n, and all
     * are numbered 1, 2, 3, ... without gaps (those between its old place and n move by one).
     *
     * @param i index in {@link #strokes()}
     * @param n the new number, 1 to the count of strokes
     * @return the new pattern
     * @throws IllegalArgumentException when n is out of that range
     */
    public Pattern withStrokeNumber(int i, int n) {
        if (n < 1 || n > strokes.size()) throw new IllegalArgumentException("stroke number must lie in 1.." + strokes.size() + ", not " + n);
        Stroke2D moved = strokes.get(i);
        List<Stroke2D> k = new ArrayList<>(strokes);
        k.remove(i);
        k.sort(Comparator.comparingInt(Stroke2D::order));
        k.add(n - 1, moved);
        for (int r = 0; r < k.size(); r++) k.set(r, k.get(r).withOrder(r + 1));
        return new Pattern(pieces, seams, k);
    }

    /** @return the pattern with strokes sorted by order number and renumbered 1, 2, 3, ... */
    public Pattern withStrokesRenumbered() {
        List<Stroke2D> k = new ArrayList<>(strokes);
        k.sort(Comparator.comparingInt(Stroke2D::order));
        for (int i = 0; i < k.size(); i++) k.set(i, k.get(i).withOrder(i + 1));
        return new Pattern(pieces, seams, k);
    }

    /** @return the total area of the pieces, square metres */
    public double area() {
        double a = 0;
        for (Piece p : pieces) a += p.outline().area();
        return a;
    }

    @Override
    public boolean equals(Object o) {
        if (!(o instanceof Pattern)) return false;
        Pattern p = (Pattern) o;
        return pieces.equals(p.pieces) && seams.equals(p.seams) && strokes.equals(p.strokes);
    }

    @Override
    public int hashCode() {
        return (pieces.hashCode() * 31 + seams.hashCode()) * 31 + strokes.hashCode();
    }
}
