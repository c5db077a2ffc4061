package dev.kitsuke.ui;

import static dev.kitsuke.ui.PaneControls.bind;
import static dev.kitsuke.ui.PaneControls.button;
import static dev.kitsuke.ui.PaneControls.toggleButton;

import dev.kitsuke.ui.editor.ToolBarRows;
import dev.kitsuke.wrap.StrokeSet;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.util.ArrayList;
import java.util.List;
import javax.swing.Action;
import javax.swing.BoxLayout;
import javax.swing.JPanel;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;

/**
 * The left pane's own commands: Wrap, the stroke tool (Draw, Laser) and the edits of strokes, Relax, and the
 * wrap's settings (grow flat, Refine); with the tool bar rows, the keys and the Garment menu that hold them
 * beside the drag, strain and bone controls. Event thread.
 */
final class DressingActions {
    /** Wrap (Ctrl+Enter, W), "Wrap again" with strokes on the cloth. */
    final Action wrap;
    /** Draw and Laser. */
    final StrokeTools strokes;
    /** Delete the selected stroke. */
    final Action delete;
    /** Renumber the strokes 1, 2, 3... */
    final Action renumber;
    /** Give the selected stroke another number. */
    final Action number;
    /** Remove every stroke. */
    final Action clear;
    /** Relax the garment continuously while on. */
    final ToggleAction relax;
    /** Wrap grows flat from the cloth (for comparison). */
    final ToggleAction fromCloth;
    /** Wrap refines the cloth (adaptive √3). */
    final ToggleAction refine;

    /**
     * @param pane    the pane the commands act on
     * @param editing the strokes' edits
     * @param status  the status bar
     * @param history the pane's edit history (Refine is a step)
     */
    DressingActions(DressingPane pane, StrokeEditing editing, StatusBar status, DressingHistory history) {
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        wrap = PaneControls.action("Wrap", "<html><b>Wrap (Ctrl+Enter, or W in the 3D view)</b><br>Put the garment on the body: pattern stroke <i>k</i> goes along body stroke <i>k</i>,"
                + "<br>the rest grows from there. With strokes on the cloth: wrap again with those (Fig. 3).</html>",
                KeyStroke.getKeyStroke(KeyEvent.VK_ENTER, ctrl), pane::wrap);
        strokes = new StrokeTools(pane::setDrawing);
        delete = PaneControls.action("Delete stroke", "<html><b>Delete stroke (Delete)</b><br>Remove the selected stroke (click a stroke to select it); the others keep their numbers,<br>and the next stroke drawn takes its number.</html>",
                null, editing::deleteSelected);
        renumber = PaneControls.action("Renumber", "<html><b>Renumber strokes (Ctrl+R)</b><br>Close the gaps: number the strokes on the body and on the cloth 1, 2, 3...</html>",
                null, editing::renumber);
        number = PaneControls.action("Set number\u2026", "<html><b>Set the stroke's number (N)</b><br>Give the selected stroke another number; the strokes between shift by one.</html>",
                null, editing::askNumber);
        clear = PaneControls.action("Clear strokes", "<html><b>Clear strokes (Shift+Delete)</b><br>Remove every stroke drawn in the 3D view, on the body and on the cloth.</html>",
                null, () -> editing.edit("Clear strokes", StrokeSet.EMPTY, "Strokes cleared"));
        relax = new ToggleAction("Relax", "<html><b>Relax (Ctrl+Space)</b><br>Run the cloth relaxation continuously while on (gravity, stretch, bending, collision).</html>",
                KeyStroke.getKeyStroke(KeyEvent.VK_SPACE, ctrl), pane::setRelaxing);
        fromCloth = new ToggleAction("Grow flat from the cloth", "<html><b>Grow flat from the cloth</b><br>Wrap by continuing the placed cloth flat, "
                + "only pushed out of the body (Fig. 8 left), for comparison.<br>Off (the default): each piece grows along the body from its strokes, "
                + "its seams sewn afterwards.</html>",
                null, on -> status.show(on ? "Wrap grows flat from the cloth (for comparison)" : "Wrap grows each piece along the body"));
        ToggleAction[] self = new ToggleAction[1];
        refine = self[0] = new ToggleAction("Refine", "<html><b>Refine (adaptive \u221a3)</b><br>Wrap subdivides the cloth where its edges may cut into a strongly curved body"
                + "<br>(\u221a3 subdivision, Fig. 14): finer triangles there, more of them to relax. Takes effect at the next Wrap.</html>",
                null, on -> {
                    status.show(on ? "Wrap refines the cloth where it may cut into the body" : "Wrap keeps the meshed triangles");
                    history.toggled("Refine", self[0], on);
                });
    }

    /**
     * Two rows, so that every control shows at the window's default width: strokes and Wrap; then tools and
     * views. Each wraps on to another row where the pane is narrower.
     *
     * @param controls the drag and pin tools
     * @param strain   the strain maps
     * @param bones    bone editing
     * @param extra    the window's toggles (wireframe, bones)
     * @return the rows
     */
    JPanel toolBar(DragControls controls, StrainToggles strain, BoneControls bones, List<Action> extra) {
        JToolBar strokesBar = bar();
        strokesBar.add(wrap).setFocusable(false);
        strokesBar.addSeparator();
        strokesBar.add(toggleButton(strokes.draw, "Draw"));
        strokesBar.add(toggleButton(strokes.laser, "Laser"));
        strokesBar.add(button(delete, "Delete"));
        strokesBar.add(button(renumber, "Renumber"));
        strokesBar.add(button(clear, "Clear"));
        JToolBar garmentBar = bar();
        controls.addTo(garmentBar);
        garmentBar.addSeparator();
        garmentBar.add(toggleButton(relax, "Relax"));
        garmentBar.add(toggleButton(refine, "Refine"));
        garmentBar.add(toggleButton(strain.edge, "Strain"));
        garmentBar.addSeparator();
        garmentBar.add(toggleButton(bones.edit, "Edit bones"));
        for (Action a : extra) garmentBar.add(a.getValue(Action.SELECTED_KEY) != null ? toggleButton(a, null) : button(a, null));
        JPanel rows = new JPanel();
        rows.setLayout(new BoxLayout(rows, BoxLayout.Y_AXIS));
        ToolBarRows.wrap(strokesBar);
        ToolBarRows.wrap(garmentBar);
        rows.add(strokesBar);
        rows.add(garmentBar);
        return rows;
    }

    private static JToolBar bar() {
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        return bar;
    }

    /**
     * Binds the keys while the focus is in the pane.
     *
     * @param pane   the pane
     * @param escape what Esc does (cancels a wrap, else the gesture)
     */
    void bindKeys(DressingPane pane, Runnable escape) {
        bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_W, 0), "wrap", wrap);
        bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_K, 0), "draw", strokes.draw);
        bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_L, 0), "laser", strokes.laser);
        bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0), "delete", delete);
        bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_BACK_SPACE, 0), "delete", delete);
        bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_R, InputEvent.CTRL_DOWN_MASK), "renumber", renumber);
        bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_N, 0), "number", number);
        bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, InputEvent.SHIFT_DOWN_MASK), "clear", clear);
        bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0), "escape", PaneControls.action("escape", "escape", null, escape));
    }

    /**
     * @param strain   the strain maps
     * @param controls the drag and pin tools
     * @param bones    bone editing
     * @return the actions for the window's Garment menu, in order (null: a separator)
     */
    List<Action> menuActions(StrainToggles strain, DragControls controls, BoneControls bones) {
        List<Action> out = new ArrayList<>(List.of(wrap, fromCloth, refine, relax, strain.edge, strain.area));
        out.add(null);
        out.addAll(List.of(strokes.draw, strokes.laser, delete, number, renumber, clear));
        out.add(null);
        out.addAll(controls.menuActions());
        out.add(null);
        out.addAll(bones.menuActions());
        return out;
    }

    /**
     * Enables what can be done now.
     *
     * @param idle     whether no wrap runs
     * @param body     whether there is a body
     * @param garment  whether there is a garment
     * @param again    whether Wrap wraps again (a garment with strokes on it)
     * @param selected whether a stroke is selected
     */
    void update(boolean idle, boolean body, boolean garment, boolean again, boolean selected) {
        wrap.putValue(Action.NAME, again ? "Wrap again" : "Wrap");
        wrap.setEnabled(idle && body);
        delete.setEnabled(selected);
        number.setEnabled(selected);
        relax.setEnabled(idle && garment);
    }
}
