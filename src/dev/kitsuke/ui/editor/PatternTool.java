package dev.kitsuke.ui.editor;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import java.awt.event.KeyEvent;
import java.util.Set;

/**
 * The common part of the editor's tools: the context they edit, their name and tooltip, key handling
 * (Enter finishes, Escape cancels, Backspace steps back) and committing an edit, which the document may
 * refuse.
 */
public abstract class PatternTool implements EditorTool {
    /** Hit distance on screen, pixels. */
    public static final double HIT_PX = 6;
    /** Snapping distance on screen, pixels. */
    public static final double SNAP_PX = 8;

    /** The editor this tool works in. */
    protected final EditorContext ctx;

    /** @param ctx the editor this tool works in */
    protected PatternTool(EditorContext ctx) {
        this.ctx = ctx;
    }

    /** @return the tool's name on its button */
    public abstract String label();

    /** @return the tooltip of its button: what it does and its gestures */
    public abstract String tooltip();

    /** @return the glyph on its button */
    public abstract ToolIcons.Glyph glyph();

    /** @return the one-key shortcut that picks the tool */
    public abstract char shortcut();

    /** @return the status bar line shown when the tool is picked */
    public abstract String hint();

    /**
     * A key typed while the tool is active (the editor handles the others).
     *
     * @param keyCode a {@link KeyEvent} key code
     * @return true when the tool used it
     */
    public boolean keyPressed(int keyCode) {
        return false;
    }

    /**
     * Abandons the gesture in progress (Escape).
     *
     * @return true when there was one
     */
    public boolean cancel() {
        return false;
    }

    /** @return the mouse cursor over the canvas while the tool is active */
    public java.awt.Cursor cursor() {
        return java.awt.Cursor.getPredefinedCursor(java.awt.Cursor.CROSSHAIR_CURSOR);
    }

    @Override
    public void activated(PatternCanvas canvas) {
        canvas.setCursor(cursor());
    }

    @Override
    public void deactivated() {
        cancel();
        ctx.setPreview(null);
    }

    /** @return the hit distance in metres at the current zoom */
    protected double hitTolerance() {
        return ctx.metres(HIT_PX);
    }

    /**
     * Snaps a layout point with the editor's snapper.
     *
     * @param x          layout x
     * @param y          layout y
     * @param skipPieces pieces whose points do not attract
     * @param skipPiece  piece of a point that does not attract, or -1
     * @param skipVertex that point's vertex index
     * @param extra      more attracting points, #E*2 packed layout xy
     * @return the snapped point
     */
    protected Snapper.Result snap(double x, double y, Set<Integer> skipPieces, int skipPiece, int skipVertex, double[] extra) {
        return ctx.snapper().snap(ctx.document().pattern(), x, y, ctx.metres(SNAP_PX), skipPieces, skipPiece, skipVertex, extra);
    }

    /**
     * Commits an edit; a refusal goes to the status bar and leaves the document as it was.
     *
     * @param name  what the edit does
     * @param after the pattern after it
     * @return true when the edit was applied
     */
    protected boolean commit(String name, Pattern after) {
        ctx.setPreview(null);
        try {
            ctx.document().apply(name, after);
            return true;
        } catch (BadInputException e) {
            ctx.refuse(e.getMessage());
            return false;
        } finally {
            ctx.repaint();
        }
    }
}
