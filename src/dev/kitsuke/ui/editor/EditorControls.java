package dev.kitsuke.ui.editor;

import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.util.Map;
import javax.swing.Action;
import javax.swing.ButtonGroup;
import javax.swing.InputMap;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JSpinner;
import javax.swing.JToggleButton;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;

/**
 * The pattern editor's tool bar (its tools as one choice, the commands on the selection, Undo and Redo,
 * snapping, the mesh and its edge length) and its keys, which work while the focus is in the editor.
 */
final class EditorControls {
    /** An arrow key's nudge, metres (Shift: ten times as far). */
    private static final double NUDGE = 0.001;

    private EditorControls() {
    }

    /**
     * @param ed          the editor
     * @param toolButtons gets each tool's button, by the tool's label
     * @param undo        Undo
     * @param redo        Redo
     * @param snap        the snapping toggle
     * @param wire        the mesh wireframe toggle
     * @return the tool bar
     */
    static JToolBar toolBar(PatternEditor ed, Map<String, JToggleButton> toolButtons, Action undo, Action redo, JToggleButton snap, JToggleButton wire) {
        JToolBar bar = ToolBarRows.wrap(new JToolBar());
        bar.setFloatable(false);
        ButtonGroup group = new ButtonGroup();
        for (PatternTool t : ed.tools().values()) {
            JToggleButton b = new JToggleButton(new ToolIcons(t.glyph()));
            b.setToolTipText(t.tooltip());
            b.setFocusable(false);
            b.addActionListener(e -> ed.selectTool(t.label()));
            group.add(b);
            bar.add(b);
            toolButtons.put(t.label(), b);
        }
        Map<String, Action> commands = ed.commands();
        bar.addSeparator();
        bar.add(button(ToolIcons.Glyph.DUPLICATE, commands.get("Duplicate")));
        bar.add(button(ToolIcons.Glyph.MIRROR, commands.get("Mirror left-right")));
        bar.add(button(ToolIcons.Glyph.FLIP, commands.get("Flip")));
        bar.add(button(ToolIcons.Glyph.DELETE, commands.get("Delete")));
        bar.add(button(ToolIcons.Glyph.RENUMBER, commands.get("Renumber strokes")));
        bar.addSeparator();
        bar.add(button(ToolIcons.Glyph.UNDO, undo));
        bar.add(button(ToolIcons.Glyph.REDO, redo));
        bar.addSeparator();
        snap.setFocusable(false);
        wire.setFocusable(false);
        bar.add(snap);
        bar.add(wire);
        JSpinner edge = EdgeLengthField.create(ed.meshOverlay(), () -> ed.document().pattern(), ed::refuse);
        JLabel edgeLabel = new JLabel(" edge ");
        edgeLabel.setToolTipText(edge.getToolTipText());
        bar.add(edgeLabel);
        bar.add(edge);
        bar.add(new JLabel(" cm "));
        return bar;
    }

    /**
     * Makes the commands on the selection, in menu order.
     *
     * @param ed   the editor
     * @param into gets them by name
     */
    static void addCommands(PatternEditor ed, Map<String, Action> into) {
        command(into, "Duplicate", "<html><b>Duplicate (Ctrl+D)</b><br>Copy the selected pieces, offset by 3 cm.</html>", () -> EditCommands.duplicate(ed));
        command(into, "Mirror left-right", "<html><b>Mirror (H)</b><br>Mirror the selected pieces left-right; Shift+H mirrors top-bottom.</html>",
                () -> EditCommands.mirror(ed, true));
        command(into, "Mirror top-bottom", "<html><b>Mirror top-bottom (Shift+H)</b><br>Mirror the selected pieces top-bottom.</html>",
                () -> EditCommands.mirror(ed, false));
        command(into, "Flip", "<html><b>Flip (F)</b><br>Turn the selected pieces over: the fill shows which side faces you<br>"
                + "(blue: front / outer side, amber: back / inner side), as on the body.</html>", () -> EditCommands.flip(ed));
        command(into, "Rename\u2026", "<html><b>Rename (F2)</b><br>Rename the selected piece.</html>", ed::askRename);
        command(into, "Delete", "<html><b>Delete (Del)</b><br>Delete the selected pieces, point, seam or stroke.</html>", () -> EditCommands.deleteSelection(ed));
        command(into, "Select all", "<html><b>Select all (Ctrl+A)</b><br>Select every piece.</html>", () -> EditCommands.selectAll(ed));
        command(into, "Renumber strokes", "<html><b>Renumber strokes (Ctrl+R)</b><br>Number the strokes 1, 2, 3... again, closing gaps.</html>",
                () -> EditCommands.renumberStrokes(ed));
        command(into, "Set stroke number\u2026", "<html><b>Set stroke number (N)</b><br>Give the selected stroke another number:"
                + " the strokes between shift by one.<br>Stroke <i>k</i> pairs with body stroke <i>k</i>.</html>", ed::askStrokeNumber);
        command(into, "Reverse seam", "<html><b>Reverse seam (O)</b><br>Turn the selected seam so the other ends meet.</html>", () -> EditCommands.reverseSeam(ed));
    }

    private static void command(Map<String, Action> into, String name, String tip, Runnable r) {
        into.put(name, PatternEditor.action(name, tip, r));
    }

    /**
     * @param undo     Undo
     * @param redo     Redo
     * @param commands the commands on the selection, in menu order
     * @return a new Edit menu: Undo and Redo with their accelerators, then the commands with their keys
     */
    static JMenu editMenu(Action undo, Action redo, Map<String, Action> commands) {
        JMenu menu = new JMenu("Edit");
        menu.setMnemonic(KeyEvent.VK_E);
        menu.add(undo).setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK));
        menu.add(redo).setAccelerator(KeyStroke.getKeyStroke(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK));
        menu.addSeparator();
        for (Map.Entry<String, Action> c : commands.entrySet()) {
            if (c.getKey().equals("Select all") || c.getKey().equals("Renumber strokes")) menu.addSeparator();
            menu.add(PaneKeys.item(c.getValue()));
        }
        return menu;
    }

    private static JButton button(ToolIcons.Glyph glyph, Action a) {
        a.putValue(Action.SMALL_ICON, new ToolIcons(glyph));
        JButton b = new JButton(a);
        b.setHideActionText(true);
        b.setFocusable(false);
        return b;
    }

    /**
     * Binds the editor's keys: the tools' letters, Del, Enter, Esc, the commands, Undo and Redo, G, M, Home,
     * F2 and the arrows.
     *
     * @param ed the editor
     */
    static void bindKeys(PatternEditor ed) {
        InputMap in = ed.getInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT);
        int ctrl = InputEvent.CTRL_DOWN_MASK, shift = InputEvent.SHIFT_DOWN_MASK;
        for (PatternTool t : ed.tools().values()) bind(ed, in, KeyStroke.getKeyStroke(t.shortcut(), 0), "tool " + t.label(), () -> ed.selectTool(t.label()));
        Map<String, Action> c = ed.commands();
        bind(ed, in, KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0), "delete", ed::deleteKey);
        // Del also removes the point of an outline being drawn; the menu's Delete shows it
        c.get("Delete").putValue(PaneKeys.KEY, KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0));
        bind(ed, in, KeyStroke.getKeyStroke(KeyEvent.VK_BACK_SPACE, 0), "backspace", ed::deleteKey);
        bind(ed, in, KeyStroke.getKeyStroke(KeyEvent.VK_ENTER, 0), "enter", () -> ed.activeTool().keyPressed(KeyEvent.VK_ENTER));
        bind(ed, in, KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0), "escape", ed::escape);
        PaneKeys.bind(ed, KeyStroke.getKeyStroke(KeyEvent.VK_D, ctrl), "duplicate", c.get("Duplicate"));
        PaneKeys.bind(ed, KeyStroke.getKeyStroke(KeyEvent.VK_A, ctrl), "select all", c.get("Select all"));
        PaneKeys.bind(ed, KeyStroke.getKeyStroke(KeyEvent.VK_R, ctrl), "renumber", c.get("Renumber strokes"));
        bind(ed, in, KeyStroke.getKeyStroke(KeyEvent.VK_Z, ctrl), "undo", ed::undo);
        bind(ed, in, KeyStroke.getKeyStroke(KeyEvent.VK_Z, ctrl | shift), "redo", ed::redo);
        bind(ed, in, KeyStroke.getKeyStroke(KeyEvent.VK_Y, ctrl), "redo", ed::redo);
        PaneKeys.bind(ed, KeyStroke.getKeyStroke(KeyEvent.VK_F, 0), "flip", c.get("Flip"));
        PaneKeys.bind(ed, KeyStroke.getKeyStroke(KeyEvent.VK_H, 0), "mirror", c.get("Mirror left-right"));
        PaneKeys.bind(ed, KeyStroke.getKeyStroke(KeyEvent.VK_H, shift), "mirror v", c.get("Mirror top-bottom"));
        PaneKeys.bind(ed, KeyStroke.getKeyStroke(KeyEvent.VK_O, 0), "reverse seam", c.get("Reverse seam"));
        bind(ed, in, KeyStroke.getKeyStroke(KeyEvent.VK_G, 0), "snap", () -> ed.switchSnapping(!ed.snapper().isEnabled()));
        bind(ed, in, KeyStroke.getKeyStroke(KeyEvent.VK_M, 0), "wireframe", () -> ed.setWireframe(!ed.meshOverlay().isEnabled()));
        bind(ed, in, KeyStroke.getKeyStroke(KeyEvent.VK_HOME, 0), "fit", ed::fitToPattern);
        PaneKeys.bind(ed, KeyStroke.getKeyStroke(KeyEvent.VK_F2, 0), "rename", c.get("Rename\u2026"));
        PaneKeys.bind(ed, KeyStroke.getKeyStroke(KeyEvent.VK_N, 0), "stroke number", c.get("Set stroke number\u2026"));
        int[][] arrows = {{KeyEvent.VK_LEFT, -1, 0}, {KeyEvent.VK_RIGHT, 1, 0}, {KeyEvent.VK_UP, 0, 1}, {KeyEvent.VK_DOWN, 0, -1}};
        for (int[] a : arrows) {
            bind(ed, in, KeyStroke.getKeyStroke(a[0], 0), "nudge " + a[0], () -> EditCommands.nudge(ed, a[1] * NUDGE, a[2] * NUDGE));
            bind(ed, in, KeyStroke.getKeyStroke(a[0], shift), "nudge10 " + a[0], () -> EditCommands.nudge(ed, a[1] * 10 * NUDGE, a[2] * 10 * NUDGE));
        }
    }

    private static void bind(PatternEditor ed, InputMap in, KeyStroke key, String name, Runnable r) {
        in.put(key, name);
        ed.getActionMap().put(name, PatternEditor.action(name, name, r));
    }
}
