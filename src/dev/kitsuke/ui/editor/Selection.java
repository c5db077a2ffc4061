package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import java.util.ArrayList;
import java.util.List;
import java.util.TreeSet;

/**
 * What is selected in the editor: pieces (by index, ascending), or one outline point of one piece, or one
 * seam, or one stroke. Immutable; -1 means none.
 *
 * @param pieces selected piece indices, ascending
 * @param point  selected outline vertex of the single selected piece, or -1
 * @param seam   selected seam index, or -1
 * @param stroke selected stroke index (in {@link Pattern#strokes()}), or -1
 */
public record Selection(List<Integer> pieces, int point, int seam, int stroke) {
    /** Nothing selected. */
    public static final Selection NONE = new Selection(List.of(), -1, -1, -1);

    /**
     * Copies and sorts the piece indices.
     *
     * @param pieces selected piece indices
     * @param point  selected outline vertex, or -1
     * @param seam   selected seam, or -1
     * @param stroke selected stroke, or -1
     */
    public Selection {
        pieces = List.copyOf(new TreeSet<>(pieces));
    }

    /**
     * @param pieces piece indices
     * @return a selection of these pieces
     */
    public static Selection ofPieces(List<Integer> pieces) {
        return new Selection(pieces, -1, -1, -1);
    }

    /**
     * @param piece a piece index
     * @return a selection of that piece
     */
    public static Selection ofPiece(int piece) {
        return ofPieces(List.of(piece));
    }

    /**
     * @param piece  piece index
     * @param vertex vertex index on it
     * @return a selection of that outline point
     */
    public static Selection ofPoint(int piece, int vertex) {
        return new Selection(List.of(piece), vertex, -1, -1);
    }

    /**
     * @param seam seam index
     * @return a selection of that seam
     */
    public static Selection ofSeam(int seam) {
        return new Selection(List.of(), -1, seam, -1);
    }

    /**
     * @param stroke stroke index
     * @return a selection of that stroke
     */
    public static Selection ofStroke(int stroke) {
        return new Selection(List.of(), -1, -1, stroke);
    }

    /** @return true when nothing is selected */
    public boolean isEmpty() {
        return pieces.isEmpty() && seam < 0 && stroke < 0;
    }

    /**
     * @param piece piece index
     * @return true when that piece is selected
     */
    public boolean hasPiece(int piece) {
        return pieces.contains(piece);
    }

    /**
     * @param piece piece index
     * @return this selection with the piece added, or removed when it was selected
     */
    public Selection togglePiece(int piece) {
        List<Integer> p = new ArrayList<>(pieces);
        if (!p.remove(Integer.valueOf(piece))) p.add(piece);
        return ofPieces(p);
    }

    /**
     * Drops whatever no longer exists in a pattern (after an undo, say).
     *
     * @param p the pattern
     * @return this selection restricted to p
     */
    public Selection validIn(Pattern p) {
        List<Integer> keep = new ArrayList<>();
        for (int i : pieces) if (i < p.pieces().size()) keep.add(i);
        int pt = keep.size() == 1 && point >= 0 && point < p.pieces().get(keep.get(0)).outline().size() ? point : -1;
        return new Selection(keep, pt, seam < p.seams().size() ? seam : -1, stroke < p.strokes().size() ? stroke : -1);
    }
}
