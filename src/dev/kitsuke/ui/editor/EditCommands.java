package dev.kitsuke.ui.editor;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternEdits;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import dev.kitsuke.pattern.Stroke2D;
import java.util.ArrayList;
import java.util.List;

/**
 * The editor's commands that are not gestures (Delete, Duplicate, Mirror, Flip, nudging, Select all,
 * Renumber strokes, Reverse seam), each applied to the context's selection as one undoable edit. A
 * refused edit goes to the status bar and changes nothing. Each returns true when it changed the pattern.
 */
public final class EditCommands {
    /** Offset of a duplicate from its original, metres. */
    public static final double DUPLICATE_OFFSET = 0.03;

    private EditCommands() {
    }

    private static boolean apply(EditorContext ctx, String name, Pattern after) {
        try {
            ctx.document().apply(name, after);
            ctx.repaint();
            return true;
        } catch (BadInputException e) {
            ctx.refuse(e.getMessage());
            return false;
        }
    }

    /**
     * Deletes the selected outline point, or stroke, or seam, or pieces (with their seams and strokes).
     *
     * @param ctx the editor
     * @return true when something was deleted
     */
    public static boolean deleteSelection(EditorContext ctx) {
        Selection sel = ctx.selection();
        Pattern p = ctx.document().pattern();
        if (sel.point() >= 0) return removePoint(ctx, sel.pieces().get(0), sel.point());
        if (sel.stroke() >= 0) {
            int order = p.strokes().get(sel.stroke()).order();
            if (!apply(ctx, "Delete stroke", p.withStrokeRemoved(sel.stroke()))) return false;
            ctx.select(Selection.NONE);
            ctx.status("Deleted stroke " + order + ": the next stroke drawn takes its number (Renumber, Ctrl+R, closes the gap instead)");
            return true;
        }
        if (sel.seam() >= 0) {
            if (!apply(ctx, "Delete seam", p.withSeamRemoved(sel.seam()))) return false;
            ctx.select(Selection.NONE);
            ctx.status("Deleted the seam");
            return true;
        }
        if (sel.pieces().isEmpty()) {
            ctx.status("Nothing selected to delete");
            return false;
        }
        Pattern q = p;
        List<Integer> desc = new ArrayList<>(sel.pieces());
        desc.sort((a, b) -> b - a);
        for (int i : desc) q = q.withPieceRemoved(i);
        if (!apply(ctx, desc.size() == 1 ? "Delete piece" : "Delete pieces", q)) return false;
        ctx.select(Selection.NONE);
        ctx.status("Deleted " + SelectTool.describe(p, sel.pieces()));
        return true;
    }

    /**
     * Removes an outline point, merging its two edges.
     *
     * @param ctx    the editor
     * @param piece  piece index
     * @param vertex vertex index
     * @return true when removed
     */
    public static boolean removePoint(EditorContext ctx, int piece, int vertex) {
        Pattern p = ctx.document().pattern();
        if (p.pieces().get(piece).outline().size() <= 3) {
            ctx.refuse("'" + p.pieces().get(piece).name() + "' keeps at least 3 points");
            return false;
        }
        if (!apply(ctx, "Delete point", PatternEdits.removeVertex(p, piece, vertex))) return false;
        ctx.select(Selection.ofPiece(piece));
        ctx.status("Removed point " + (vertex + 1) + " of '" + p.pieces().get(piece).name() + "'");
        return true;
    }

    /**
     * Duplicates the selected pieces (offset down and right); the copies become the selection.
     *
     * @param ctx the editor
     * @return true when pieces were duplicated
     */
    public static boolean duplicate(EditorContext ctx) {
        List<Integer> sel = ctx.selection().pieces();
        if (sel.isEmpty()) {
            ctx.status("Select pieces to duplicate");
            return false;
        }
        Pattern p = ctx.document().pattern();
        List<Integer> copies = new ArrayList<>();
        for (int i : sel) {
            p = PatternEdits.duplicate(p, i, DUPLICATE_OFFSET, -DUPLICATE_OFFSET);
            copies.add(p.pieces().size() - 1);
        }
        if (!apply(ctx, "Duplicate", p)) return false;
        ctx.select(Selection.ofPieces(copies));
        ctx.status("Duplicated " + SelectTool.describe(ctx.document().pattern(), copies));
        return true;
    }

    /**
     * Mirrors each selected piece across its own centre line.
     *
     * @param ctx        the editor
     * @param horizontal true for left-right, false for top-bottom
     * @return true when mirrored
     */
    public static boolean mirror(EditorContext ctx, boolean horizontal) {
        List<Integer> sel = ctx.selection().pieces();
        if (sel.isEmpty()) {
            ctx.status("Select pieces to mirror");
            return false;
        }
        Pattern p = ctx.document().pattern();
        for (int i : sel) p = PatternEdits.mirror(p, i, horizontal);
        if (!apply(ctx, horizontal ? "Mirror left-right" : "Mirror top-bottom", p)) return false;
        ctx.select(Selection.ofPieces(sel));
        ctx.status("Mirrored " + SelectTool.describe(p, sel));
        return true;
    }

    /**
     * Turns the selected pieces over: their front (outer) side changes between facing the viewer and away.
     *
     * @param ctx the editor
     * @return true when flipped
     */
    public static boolean flip(EditorContext ctx) {
        List<Integer> sel = ctx.selection().pieces();
        if (sel.isEmpty()) {
            ctx.status("Select pieces to flip");
            return false;
        }
        Pattern p = ctx.document().pattern();
        List<Piece> pieces = new ArrayList<>(p.pieces());
        for (int i : sel) pieces.set(i, pieces.get(i).withFlipped(!pieces.get(i).flipped()));
        if (!apply(ctx, "Flip", p.withPieces(pieces))) return false;
        Piece first = pieces.get(sel.get(0));
        ctx.status(SelectTool.describe(p, sel) + (sel.size() == 1 ? " now shows its " + (first.flipped() ? "back (inner) side" : "front (outer) side")
                : " flipped"));
        return true;
    }

    /**
     * Moves the selected outline point, or the selected pieces, by a small step.
     *
     * @param ctx the editor
     * @param dx  metres
     * @param dy  metres
     * @return true when moved
     */
    public static boolean nudge(EditorContext ctx, double dx, double dy) {
        Selection sel = ctx.selection();
        Pattern p = ctx.document().pattern();
        if (sel.point() >= 0) {
            int piece = sel.pieces().get(0);
            Piece pc = p.pieces().get(piece);
            double[] q = SelectTool.layoutVertex(p, piece, sel.point());
            double[] l = pc.fromLayout(q[0] + dx, q[1] + dy, new double[2]);
            return apply(ctx, "Nudge point", p.withPiece(piece, pc.withOutline(pc.outline().withVertex(sel.point(), l[0], l[1]))));
        }
        if (sel.pieces().isEmpty()) return false;
        return apply(ctx, "Nudge", SelectTool.translated(p, sel.pieces(), dx, dy));
    }

    /**
     * Selects every piece.
     *
     * @param ctx the editor
     * @return true when there was a piece
     */
    public static boolean selectAll(EditorContext ctx) {
        int n = ctx.document().pattern().pieces().size();
        List<Integer> all = new ArrayList<>();
        for (int i = 0; i < n; i++) all.add(i);
        ctx.select(Selection.ofPieces(all));
        ctx.status(n == 0 ? "No pieces" : "Selected all " + n + " pieces");
        return n > 0;
    }

    /**
     * Renumbers the strokes 1, 2, 3, ... in their current order, closing gaps left by deletions.
     *
     * @param ctx the editor
     * @return true when a number changed
     */
    public static boolean renumberStrokes(EditorContext ctx) {
        Pattern p = ctx.document().pattern();
        Pattern q = p.withStrokesRenumbered();
        boolean changed = !q.equals(p);
        if (changed && !apply(ctx, "Renumber strokes", q)) return false;
        ctx.select(Selection.NONE);
        if (!changed) {
            ctx.status("Strokes are already numbered 1.." + p.strokes().size());
            return false;
        }
        // the k-th lowest number becomes k: say which changed, since each now pairs with the body stroke of its new number
        int[] old = p.strokes().stream().mapToInt(Stroke2D::order).sorted().toArray();
        StringBuilder said = new StringBuilder();
        for (int r = 0; r < old.length; r++) {
            if (old[r] != r + 1) said.append(said.length() == 0 ? "" : ", ").append(old[r]).append(" \u2192 ").append(r + 1);
        }
        ctx.status("Strokes renumbered: " + said + " (each pairs with the body stroke of its new number)");
        return true;
    }

    /**
     * Turns the selected seam's orientation: the other end of its second edge meets the start of the first.
     *
     * @param ctx the editor
     * @return true when reversed
     */
    public static boolean reverseSeam(EditorContext ctx) {
        int s = ctx.selection().seam();
        if (s < 0) {
            ctx.status("Select a seam to reverse");
            return false;
        }
        Pattern p = ctx.document().pattern();
        Seam m = p.seams().get(s);
        List<Seam> seams = new ArrayList<>(p.seams());
        seams.set(s, new Seam(m.pieceA(), m.edgeA(), m.a0(), m.a1(), m.pieceB(), m.edgeB(), m.b0(), m.b1(), !m.reversed()));
        if (!apply(ctx, "Reverse seam", p.withSeams(seams))) return false;
        ctx.status("Seam reversed: " + SewTool.describe(ctx.document().pattern(), seams.get(s)));
        return true;
    }

    /**
     * Gives the selected stroke another number ({@link Pattern#withStrokeNumber}), as N does in the 3D view:
     * the way to mend numbers that do not pair with the body's.
     *
     * @param ctx    the editor
     * @param answer the number typed
     * @return true when a number changed
     */
    public static boolean setStrokeNumber(EditorContext ctx, String answer) {
        int i = ctx.selection().stroke();
        if (i < 0) {
            ctx.status("Select a stroke to number");
            return false;
        }
        Pattern p = ctx.document().pattern();
        int old = p.strokes().get(i).order();
        Pattern q;
        try {
            q = p.withStrokeNumber(i, Integer.parseInt(answer.trim()));
        } catch (IllegalArgumentException e) {
            String why = e instanceof NumberFormatException ? "Stroke number: '" + answer.trim() + "' is not a whole number" : e.getMessage();
            ctx.refuse(Character.toUpperCase(why.charAt(0)) + why.substring(1));
            return false;
        }
        if (q.equals(p)) return false;
        if (!apply(ctx, "Set stroke number", q)) return false;
        ctx.select(Selection.NONE);
        ctx.status("Stroke " + old + " is now number " + answer.trim() + " (the strokes are numbered 1.." + q.strokes().size()
                + "; each pairs with the body stroke of its number)");
        return true;
    }

    /**
     * Renames the single selected piece; the name must be new and not blank.
     *
     * @param ctx  the editor
     * @param name the new name (trimmed)
     * @return true when renamed
     */
    public static boolean rename(EditorContext ctx, String name) {
        List<Integer> sel = ctx.selection().pieces();
        if (sel.size() != 1) {
            ctx.status("Select one piece to rename");
            return false;
        }
        Pattern p = ctx.document().pattern();
        String n = name == null ? "" : name.trim();
        int other = p.indexOf(n);
        if (n.isEmpty() || other >= 0 && other != sel.get(0)) {
            ctx.refuse(n.isEmpty() ? "A piece needs a name" : "There is already a piece named '" + n + "'");
            return false;
        }
        Piece pc = p.pieces().get(sel.get(0));
        if (!apply(ctx, "Rename piece", p.withPiece(sel.get(0), pc.withName(n)))) return false;
        ctx.status("Renamed '" + pc.name() + "' to '" + n + "'");
        return true;
    }

    /**
     * @param p a pattern
     * @return the order numbers of its strokes in list order
     */
    public static int[] strokeNumbers(Pattern p) {
        return p.strokes().stream().mapToInt(Stroke2D::order).toArray();
    }
}
