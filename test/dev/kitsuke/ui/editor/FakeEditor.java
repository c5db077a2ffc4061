package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JPanel;
import javax.swing.undo.UndoManager;

/**
 * An editor context without a window, at 1000 px/m (1 px = 1 mm), recording status lines; drives tools
 * with synthetic mouse events in pattern coordinates.
 */
final class FakeEditor implements EditorContext {
    final PatternDocument document;
    final UndoManager undo = new UndoManager();
    final List<String> messages = new ArrayList<>();
    final List<String> refusals = new ArrayList<>();
    private final JPanel source = new JPanel();
    private Selection selection = Selection.NONE;
    private Pattern preview;
    private final Snapper snapper = new Snapper();

    FakeEditor(Pattern p) {
        document = new PatternDocument(p);
        document.addUndoableEditListener(e -> undo.addEdit(e.getEdit()));
        document.addChangeListener(q -> selection = selection.validIn(q));
    }

    Pattern current() {
        return document.pattern();
    }

    String lastRefusal() {
        return refusals.isEmpty() ? null : refusals.get(refusals.size() - 1);
    }

    private MouseEvent event(int id, double x, double y, int modifiers, int clicks) {
        return new MouseEvent(source, id, 0L, modifiers | InputEvent.BUTTON1_DOWN_MASK, (int) Math.round(x * 1000), (int) Math.round(-y * 1000),
                clicks, false, MouseEvent.BUTTON1);
    }

    void press(EditorTool t, double x, double y) {
        press(t, x, y, 0, 1);
    }

    void press(EditorTool t, double x, double y, int modifiers, int clicks) {
        t.pressed(event(MouseEvent.MOUSE_PRESSED, x, y, modifiers, clicks), new Point2D.Double(x, y));
    }

    void drag(EditorTool t, double x, double y) {
        t.dragged(event(MouseEvent.MOUSE_DRAGGED, x, y, 0, 1), new Point2D.Double(x, y));
    }

    void release(EditorTool t, double x, double y) {
        t.released(event(MouseEvent.MOUSE_RELEASED, x, y, 0, 1), new Point2D.Double(x, y));
    }

    void move(EditorTool t, double x, double y) {
        t.moved(event(MouseEvent.MOUSE_MOVED, x, y, 0, 0), new Point2D.Double(x, y));
    }

    /** Press, drag in steps to the end point, release. */
    void dragLine(EditorTool t, double x0, double y0, double x1, double y1, int steps) {
        press(t, x0, y0);
        for (int i = 1; i <= steps; i++) drag(t, x0 + (x1 - x0) * i / steps, y0 + (y1 - y0) * i / steps);
        release(t, x1, y1);
    }

    void click(EditorTool t, double x, double y) {
        press(t, x, y);
        release(t, x, y);
    }

    @Override
    public PatternDocument document() {
        return document;
    }

    @Override
    public Pattern preview() {
        return preview;
    }

    @Override
    public void setPreview(Pattern p) {
        preview = p;
    }

    @Override
    public Selection selection() {
        return selection;
    }

    @Override
    public void select(Selection s) {
        selection = s.validIn(document.pattern());
    }

    @Override
    public Snapper snapper() {
        return snapper;
    }

    @Override
    public double metres(double pixels) {
        return pixels / 1000;
    }

    @Override
    public void status(String message) {
        messages.add(message);
    }

    @Override
    public void refuse(String message) {
        refusals.add(message);
    }

    @Override
    public void repaint() {
    }
}
