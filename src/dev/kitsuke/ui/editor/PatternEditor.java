package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.ui.undo.EditHistory;
import java.awt.BorderLayout;
import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseAdapter;
import java.awt.event.MouseEvent;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JMenu;
import javax.swing.JOptionPane;
import javax.swing.JPanel;
import javax.swing.JToggleButton;
import javax.swing.KeyStroke;
import javax.swing.UIManager;
import javax.swing.event.ChangeListener;

/**
 * The 2D pattern editor (the right pane): a tool bar of gestures and commands, the {@link PatternCanvas}
 * with the pattern drawn on it, and a status bar. Implements the {@link EditorContext} its tools edit.
 * Edits go through a {@link PatternDocument}; its edit stream feeds an {@link EditHistory}, the editor's
 * own unless {@link #useUndoManager} shares the window's. Undo and Redo (its tool bar and Edit menu)
 * follow that history, whichever pane made the edit.
 */
public final class PatternEditor extends JPanel implements EditorContext {
    private static final long serialVersionUID = 1L;

    private final transient PatternDocument document;
    private final PatternCanvas canvas = new PatternCanvas();
    private final transient Snapper snapper = new Snapper();
    private final transient MeshOverlay mesh;
    private final transient Map<String, PatternTool> tools = new LinkedHashMap<>();
    private final Map<String, JToggleButton> toolButtons = new LinkedHashMap<>();
    private final JLabel message = new JLabel(" ");
    private final CursorReadout where = new CursorReadout(canvas);
    private transient EditHistory undo = new EditHistory();
    /** Whether this editor's own edit is being posted to the history. */
    private boolean posting;
    private final transient ChangeListener historyChanged = e -> {
        updateUndoActions();
        // an edit elsewhere (a body stroke, a wrap) makes the last hint here stale
        if (!posting && canvas.tool() != null) status(activeTool().hint());
    };
    private transient Selection selection = Selection.NONE;
    private transient Pattern preview;
    private final Action undoAction, redoAction;
    private final JToggleButton snapButton, wireButton;
    private final transient List<Consumer<Selection>> selectionListeners = new ArrayList<>();
    private final Map<String, Action> commands = new LinkedHashMap<>();

    /** @param pattern the pattern to edit */
    public PatternEditor(Pattern pattern) {
        super(new BorderLayout());
        document = new PatternDocument(pattern);
        mesh = new MeshOverlay(this::status, canvas::repaint);
        document.addUndoableEditListener(e -> {
            posting = true;
            try {
                undo.addEdit(e.getEdit());
            } finally {
                posting = false;
            }
        });
        document.addChangeListener(this::changed);
        undo.addChangeListener(historyChanged);
        canvas.addLayer(new PatternLayer(this, mesh));

        for (PatternTool t : List.of(new SelectTool(this), new PointTool(this), new DrawPieceTool(this), new RotateTool(this),
                new ScaleTool(this), new SewTool(this), new StrokeTool(this))) {
            tools.put(t.label(), t);
        }
        EditorControls.addCommands(this, commands);
        undoAction = action("Undo", "Undo the last edit (Ctrl+Z)", this::undo);
        redoAction = action("Redo", "Redo the edit undone (Ctrl+Shift+Z, Ctrl+Y)", this::redo);
        snapButton = new JToggleButton(new ToolIcons(ToolIcons.Glyph.SNAP), true);
        snapButton.setToolTipText("<html><b>Snap (G)</b><br>Snap points to outline points and to the grid lines.</html>");
        snapButton.addActionListener(e -> switchSnapping(snapButton.isSelected()));
        wireButton = new JToggleButton(new ToolIcons(ToolIcons.Glyph.MESH));
        wireButton.setToolTipText("<html><b>Wireframe (M)</b><br>Show the triangle mesh the cloth is made of, at the edge length beside.</html>");
        wireButton.addActionListener(e -> setWireframe(wireButton.isSelected()));

        add(EditorControls.toolBar(this, toolButtons, undoAction, redoAction, snapButton, wireButton), BorderLayout.NORTH);
        add(canvas, BorderLayout.CENTER);
        add(statusBar(), BorderLayout.SOUTH);
        EditorControls.bindKeys(this);
        canvas.addMouseListener(new MouseAdapter() {
            @Override
            public void mousePressed(MouseEvent e) {
                if (e.isPopupTrigger()) EditorPopup.show(PatternEditor.this, e);
            }

            @Override
            public void mouseReleased(MouseEvent e) {
                if (e.isPopupTrigger()) EditorPopup.show(PatternEditor.this, e);
            }
        });
        selectTool("Select");
        updateUndoActions();
    }

    /**
     * The editor's commands for a menu bar: Undo and Redo (with their accelerators, which work from
     * anywhere in the window), then the commands on the selection (their keys, shown beside them, work while
     * the editor has the focus).
     *
     * @return a new Edit menu
     */
    public JMenu editMenu() {
        return EditorControls.editMenu(undoAction, redoAction, commands);
    }

    /** @return the commands on the selection by name, in menu order */
    public Map<String, Action> commands() {
        return commands;
    }

    private JPanel statusBar() {
        JPanel bar = new JPanel(new BorderLayout(12, 0));
        bar.setBorder(BorderFactory.createCompoundBorder(BorderFactory.createMatteBorder(1, 0, 0, 0, UIManager.getColor("Separator.foreground")),
                BorderFactory.createEmptyBorder(3, 8, 3, 8)));
        // a long hint is cut short, not a reason to keep the pane wide
        message.setMinimumSize(new java.awt.Dimension(0, 0));
        bar.add(message, BorderLayout.CENTER);
        bar.add(where.label(), BorderLayout.EAST);
        return bar;
    }

    /** @return an action that runs r, with its tooltip */
    static Action action(String name, String tip, Runnable r) {
        Action a = new AbstractAction(name) {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                r.run();
            }
        };
        a.putValue(Action.SHORT_DESCRIPTION, tip);
        return a;
    }

    /** Asks for the selected piece's new name (F2). */
    void askRename() {
        if (selection.pieces().size() != 1) {
            status("Select one piece to rename");
            return;
        }
        String old = document.pattern().pieces().get(selection.pieces().get(0)).name();
        Object n = JOptionPane.showInputDialog(this, "Name of the piece:", "Rename piece", JOptionPane.PLAIN_MESSAGE, null, null, old);
        if (n != null) EditCommands.rename(this, n.toString());
    }

    /** N: asks the selected stroke's new number. */
    void askStrokeNumber() {
        int i = selection.stroke();
        if (i < 0) {
            status("Select a stroke to number");
            return;
        }
        int n = document.pattern().strokes().size(), old = document.pattern().strokes().get(i).order();
        Object a = JOptionPane.showInputDialog(this, "New number for stroke " + old + " (1 to " + n + "; the strokes are then numbered 1 to " + n
                + " in order):", "Stroke number", JOptionPane.PLAIN_MESSAGE, null, null, Math.min(Math.max(old, 1), n));
        if (a != null) EditCommands.setStrokeNumber(this, a.toString());
    }

    /** Del or Backspace: the active tool's first (a point of the outline being drawn), else the selection. */
    void deleteKey() {
        if (!activeTool().keyPressed(KeyEvent.VK_BACK_SPACE)) EditCommands.deleteSelection(this);
    }

    /** Esc: cancels the gesture, else clears the selection. */
    void escape() {
        if (!activeTool().cancel()) {
            select(Selection.NONE);
            status(activeTool().hint());
        }
    }

    /** @return the canvas, to fit or script the view */
    public PatternCanvas canvas() {
        return canvas;
    }

    /** @return the tools by label, in tool-bar order */
    public Map<String, PatternTool> tools() {
        return tools;
    }

    /** @return the active tool */
    public PatternTool activeTool() {
        return (PatternTool) canvas.tool();
    }

    /**
     * Makes a tool active, as its button or key does.
     *
     * @param label the tool's label ("Select", "Points", "Piece", "Rotate", "Scale", "Sew", "Stroke")
     */
    public void selectTool(String label) {
        PatternTool t = tools.get(label);
        if (t == null) throw new IllegalArgumentException("no tool " + label);
        canvas.setTool(t);
        toolButtons.get(label).setSelected(true);
        status(t.hint());
    }

    /** @return the mesh wireframe overlay */
    public MeshOverlay meshOverlay() {
        return mesh;
    }

    /** @param on shows or hides the mesh wireframe */
    public void setWireframe(boolean on) {
        wireButton.setSelected(on);
        mesh.setEnabled(on, document.pattern());
        if (!on) status("Wireframe hidden");
    }

    /** @param on turns snapping to points and grid on or off (as a project says: the status bar is left alone) */
    public void setSnapping(boolean on) {
        snapper.setEnabled(on);
        snapButton.setSelected(on);
    }

    /** @param on turns snapping on or off and says so (G, the tool bar) */
    void switchSnapping(boolean on) {
        setSnapping(on);
        status(on ? "Snapping on" : "Snapping off");
    }

    /**
     * Shares another edit history (the window's): from now on edits go to it, and Undo/Redo use it and
     * show its next steps.
     *
     * @param shared the history
     */
    public void useUndoManager(EditHistory shared) {
        undo.removeChangeListener(historyChanged);
        undo = shared;
        shared.addChangeListener(historyChanged);
        updateUndoActions();
    }

    /** @return the edit history in use */
    public EditHistory undoManager() {
        return undo;
    }

    /** Undoes the last edit, if any (of either pane, with a shared history). */
    public void undo() {
        status(undo.undoStep());
    }

    /** Redoes the last undone edit, if any. */
    public void redo() {
        status(undo.redoStep());
    }

    private void updateUndoActions() {
        undoAction.setEnabled(undo.canUndoStep());
        redoAction.setEnabled(undo.canRedoStep());
        undoAction.putValue(Action.NAME, undo.undoStepName());
        redoAction.putValue(Action.NAME, undo.getRedoPresentationName());
    }

    /**
     * Starts editing another pattern (an imported or opened file): clears the selection and the undo
     * history, and fits the view to it.
     *
     * @param p the pattern
     */
    public void open(Pattern p) {
        activeTool().cancel();
        setPreview(null);
        selection = Selection.NONE;
        document.set(p);
        undo.discardAllEdits();
        updateUndoActions();
        fitToPattern();
        status(p.pieces().size() + " pieces, " + p.seams().size() + " seams, " + p.strokes().size() + " strokes");
    }

    /** Fits the view to the pattern's pieces (Home); the cursor's position goes until the mouse moves. */
    public void fitToPattern() {
        where.clear();
        Rectangle2D box = null;
        for (Piece pc : document.pattern().pieces()) {
            Rectangle2D b = HitTester.layoutPath(pc).getBounds2D();
            if (box == null) box = b; else box.add(b);
        }
        if (box != null) {
            double m = 0.05 * Math.max(box.getWidth(), box.getHeight());
            canvas.fitView(new Rectangle2D.Double(box.getX() - m, box.getY() - m, box.getWidth() + 2 * m, box.getHeight() + 2 * m));
        }
    }

    private void changed(Pattern p) {
        selection = selection.validIn(p);
        mesh.update(p);
        updateUndoActions();
        canvas.repaint();
    }

    /** @param l told of every selection change */
    public void addSelectionListener(Consumer<Selection> l) {
        selectionListeners.add(l);
    }

    /** @return the cursor's position and the scale as the status bar shows them, blank until the mouse moves */
    public String cursorText() {
        return where.text();
    }

    /** @return the status bar's current message */
    public String statusMessage() {
        return message.getText();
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
        canvas.repaint();
    }

    @Override
    public Selection selection() {
        return selection;
    }

    @Override
    public void select(Selection s) {
        selection = s.validIn(document.pattern());
        for (Consumer<Selection> l : List.copyOf(selectionListeners)) l.accept(selection);
        canvas.repaint();
    }

    /** @return the snapper, its grid step that of the minor grid lines on screen */
    @Override
    public Snapper snapper() {
        snapper.setGridStep(canvas.gridStep());
        return snapper;
    }

    @Override
    public double metres(double pixels) {
        return pixels / canvas.view().scale();
    }

    @Override
    public void status(String text) {
        message.setForeground(UIManager.getColor("Label.foreground"));
        message.setText(text);
        message.setToolTipText(text);
    }

    @Override
    public void refuse(String text) {
        message.setForeground(EditorStyle.WARNING);
        message.setText("\u26a0 " + text);
        // a long line is cut at the pane's edge: the whole of it on hover
        message.setToolTipText(text);
    }

    @Override
    public void repaint() {
        super.repaint();
        if (canvas != null) canvas.repaint();
    }

    @Override
    protected boolean processKeyBinding(KeyStroke ks, KeyEvent e, int condition, boolean pressed) {
        // a letter typed into the edge length field is not a tool's key
        return !PaneKeys.typing(e) && super.processKeyBinding(ks, e, condition, pressed);
    }
}
