package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import java.util.List;
import java.util.Map;
import javax.swing.Action;
import javax.swing.JPopupMenu;

/** The pattern editor's right-click menu: selects what is under the cursor, then offers the commands on it. */
final class EditorPopup {
    private EditorPopup() {
    }

    /**
     * @param ed the editor
     * @param e  the popup trigger on its canvas
     */
    static void show(PatternEditor ed, MouseEvent e) {
        PatternCanvas canvas = ed.canvas();
        Point2D p = canvas.view().toPattern(e.getX(), e.getY(), new Point2D.Double());
        Pattern pat = ed.document().pattern();
        double tol = ed.metres(PatternTool.HIT_PX);
        int stroke = HitTester.strokeAt(pat, p.getX(), p.getY(), tol);
        int seam = stroke < 0 ? HitTester.seamAt(pat, p.getX(), p.getY(), tol) : -1;
        int piece = HitTester.pieceAt(pat, p.getX(), p.getY());
        if (stroke >= 0) ed.select(Selection.ofStroke(stroke));
        else if (seam >= 0) ed.select(Selection.ofSeam(seam));
        else if (piece >= 0 && !ed.selection().hasPiece(piece)) ed.select(Selection.ofPiece(piece));
        Selection selection = ed.selection();
        Map<String, Action> commands = ed.commands();
        JPopupMenu menu = new JPopupMenu();
        if (!selection.pieces().isEmpty()) {
            for (String name : List.of("Duplicate", "Mirror left-right", "Mirror top-bottom", "Flip", "Rename\u2026")) menu.add(commands.get(name));
        }
        if (selection.seam() >= 0) menu.add(commands.get("Reverse seam"));
        if (!selection.isEmpty()) {
            if (menu.getComponentCount() > 0) menu.addSeparator();
            menu.add(commands.get("Delete"));
        } else {
            menu.add(commands.get("Select all"));
            menu.add(commands.get("Renumber strokes"));
        }
        menu.show(canvas, e.getX(), e.getY());
    }
}
