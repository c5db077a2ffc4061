package dev.kitsuke.ui;

import static dev.kitsuke.ui.PaneControls.bind;
import static dev.kitsuke.ui.PaneControls.button;
import static dev.kitsuke.ui.PaneControls.toggleButton;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.ui.undo.EditHistory;
import dev.kitsuke.ui.view3d.StrokeTool3D;
import dev.kitsuke.ui.view3d.View3DPanel;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import dev.kitsuke.wrap.WrapResult;
import java.awt.BorderLayout;
import java.awt.GridLayout;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.DoubleSupplier;
import java.util.function.Supplier;
import javax.swing.Action;
import javax.swing.JPanel;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;

/**
 * The left pane: the 3D view with its tool bar, and dressing by strokes (PAPER.md Technique 1). It
 * holds the strokes drawn on the body and the cloth, runs Wrap off the event thread with a
 * {@link WrapRunner} (the growth is watched; Cancel restores the scene), holds the garment and relaxes it on demand, and shows the
 * garment's quality figures in the status bar. Every change of the strokes, the garment and the scene
 * is an undoable edit in the window's {@link EditHistory} (see {@link DressingHistory}).
 */
public final class DressingPane extends JPanel {
    private static final long serialVersionUID = 1L;
    /** The status line while the relaxation runs. */
    private static final String RELAXING = "Relaxing the garment";

    private final View3DPanel view;
    private final StatusBar status;
    private final transient Supplier<Pattern> pattern;
    private final transient DoubleSupplier edgeLength;
    private final transient GarmentView shown;
    private transient Body body;
    private transient Path bodyFile;
    private final transient BoneSource bones = new BoneSource();
    private final transient StrokeEditing editing;
    private final transient DressingHistory history;
    private final transient DragControls controls;
    private transient Garment garment;
    private final transient WrapRunner wrapper;

    private final transient Action wrap;
    private final transient StrokeTools strokeTools;
    private final transient Action delete;
    private final transient Action renumber;
    private final transient Action number;
    private final transient Action clear;
    private final transient ToggleAction relax;
    private final transient StrainToggles strainMaps;
    private final transient ToggleAction fromCloth;
    private final transient ToggleAction refine;
    private final transient BoneControls boneEdit;

    /**
     * @param view       the 3D view
     * @param status     the window's status bar
     * @param pattern    the pattern to wrap (the editor's, as it is now)
     * @param edgeLength the cloth edge length to mesh with, metres
     * @param extra      more toggles for the tool bar (wireframe, bones), or none
     * @param undo       the window's edit history, which this pane's edits go to
     */
    public DressingPane(View3DPanel view, StatusBar status, Supplier<Pattern> pattern, DoubleSupplier edgeLength, List<Action> extra,
            EditHistory undo) {
        super(new BorderLayout());
        this.view = view;
        this.status = status;
        this.pattern = pattern;
        this.edgeLength = edgeLength;
        DressingHistory[] h = new DressingHistory[1];
        shown = new GarmentView(view, (g, from) -> h[0].relaxed(g, from));
        history = h[0] = new DressingHistory(undo, shown, this::restored);
        undo.addGate(this::beforeUndo);
        editing = new StrokeEditing(view, status, this::clothNow, this::updateActions, history);
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        wrap = PaneControls.action("Wrap", "<html><b>Wrap (Ctrl+Enter, or W in the 3D view)</b><br>Put the garment on the body: pattern stroke <i>k</i> goes along body stroke <i>k</i>,"
                + "<br>the rest grows from there. With strokes on the cloth: wrap again with those (Fig. 3).</html>",
                KeyStroke.getKeyStroke(KeyEvent.VK_ENTER, ctrl), this::wrap);
        strokeTools = new StrokeTools(this::setDrawing);
        delete = PaneControls.action("Delete stroke", "<html><b>Delete stroke (Delete)</b><br>Remove the selected stroke (click a stroke to select it); the others keep their numbers.</html>",
                null, editing::deleteSelected);
        renumber = PaneControls.action("Renumber", "<html><b>Renumber strokes (Ctrl+R)</b><br>Close the gaps: number the strokes on the body and on the cloth 1, 2, 3...</html>",
                null, () -> editing.edit("Renumber strokes", strokes().withRenumbered(), "Strokes renumbered"));
        number = PaneControls.action("Set number\u2026", "<html><b>Set the stroke's number (N)</b><br>Give the selected stroke another number; the strokes between shift by one.</html>",
                null, editing::askNumber);
        clear = PaneControls.action("Clear strokes", "<html><b>Clear strokes (Shift+Delete)</b><br>Remove every stroke drawn in the 3D view, on the body and on the cloth.</html>",
                null, () -> editing.edit("Clear strokes", StrokeSet.EMPTY, "Strokes cleared"));
        relax = new ToggleAction("Relax", "<html><b>Relax (Ctrl+Space)</b><br>Run the cloth relaxation continuously while on (gravity, stretch, bending, collision).</html>",
                KeyStroke.getKeyStroke(KeyEvent.VK_SPACE, ctrl), this::setRelaxing);
        strainMaps = new StrainToggles(shown);
        fromCloth = new ToggleAction("Grow flat from the cloth", "<html><b>Grow flat from the cloth</b><br>Wrap by continuing the placed cloth flat, "
                + "only pushed out of the body (Fig. 8 left), for comparison.<br>Off (the default): each piece grows along the body from its strokes, "
                + "its seams sewn afterwards.</html>",
                null, on -> status.show(on ? "Wrap grows flat from the cloth (for comparison)" : "Wrap grows each piece along the body"));
        refine = new ToggleAction("Refine", "<html><b>Refine (adaptive \u221a3)</b><br>Wrap subdivides the cloth where its edges may cut into a strongly curved body"
                + "<br>(\u221a3 subdivision, Fig. 14): finer triangles there, more of them to relax. Takes effect at the next Wrap.</html>",
                null, on -> {
                    status.show(on ? "Wrap refines the cloth where it may cut into the body" : "Wrap keeps the meshed triangles");
                    history.toggled("Refine", DressingPane.this.refine, on);
                });
        controls = new DragControls(view, status, shown, strokeTools, new DragControls.Host() {
            @Override
            public void record(String name, Garment.Snapshot before) {
                recordGarmentChange(name, before);
            }

            @Override
            public void measured(ClothQuality q) {
                showQuality(q);
            }

            @Override
            public void clicked(int x, int y) {
                editing.select(x, y);
            }

            @Override
            public void moved() {
                if (strokes().count(Surface.CLOTH) > 0) editing.show(strokes(), null);
            }
        });
        wrapper = new WrapRunner(this, status, shown, bones, history, new WrapRunner.Host() {
            @Override
            public Scene scene() {
                return DressingPane.this.scene();
            }

            @Override
            public WrapRunner.Settings settings() {
                return new WrapRunner.Settings(pattern.get(), edgeLength.getAsDouble(), fromCloth.isOn(), refine.isOn());
            }

            @Override
            public void suspend() {
                shown.stopRelaxing();
                // the growing cloth replaces the garment in the view: no drag on it meanwhile
                controls.setGarment(null);
            }

            @Override
            public void put(Garment g, StrokeSet strokes) {
                DressingPane.this.put(g, strokes);
            }

            @Override
            public void changed() {
                updateActions();
            }

            @Override
            public void show(Scene s) {
                DressingPane.this.show(s);
            }
        });
        Action shownToggle = extra.stream().filter(a -> "Bones".equals(a.getValue(Action.NAME))).findFirst().orElse(null);
        boneEdit = new BoneControls(view, status, bones, undo, this::scene,
                () -> shownToggle != null && Boolean.TRUE.equals(shownToggle.getValue(Action.SELECTED_KEY)), strokeTools, controls.tools(),
                () -> controls.drawing(false));
        controls.yieldTo(boneEdit::isOn);
        add(toolbar(extra), BorderLayout.NORTH);
        add(view, BorderLayout.CENTER);
        bindKeys();
        controls.bindKeys(this);
        boneEdit.bindKeys(this);
        view.addClickListener(e -> editing.select(e.getX(), e.getY()));
        updateActions();
    }

    /** Two rows, so that every control shows at the window's default width: strokes and Wrap; then tools and views. */
    private JPanel toolbar(List<Action> extra) {
        JToolBar strokesBar = bar();
        strokesBar.add(wrap).setFocusable(false);
        strokesBar.addSeparator();
        strokesBar.add(toggleButton(strokeTools.draw, "Draw"));
        strokesBar.add(toggleButton(strokeTools.laser, "Laser"));
        strokesBar.add(button(delete, "Delete"));
        strokesBar.add(button(renumber, "Renumber"));
        strokesBar.add(button(clear, "Clear"));
        JToolBar garmentBar = bar();
        controls.addTo(garmentBar);
        garmentBar.addSeparator();
        garmentBar.add(toggleButton(relax, "Relax"));
        garmentBar.add(toggleButton(refine, "Refine"));
        garmentBar.add(toggleButton(strainMaps.edge, "Strain"));
        garmentBar.addSeparator();
        garmentBar.add(toggleButton(boneEdit.edit, "Edit bones"));
        for (Action a : extra) garmentBar.add(a.getValue(Action.SELECTED_KEY) != null ? toggleButton(a, null) : button(a, null));
        JPanel rows = new JPanel(new GridLayout(2, 1));
        rows.add(strokesBar);
        rows.add(garmentBar);
        return rows;
    }

    private static JToolBar bar() {
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        return bar;
    }

    private void bindKeys() {
        bind(this, KeyStroke.getKeyStroke(KeyEvent.VK_W, 0), "wrap", wrap);
        bind(this, KeyStroke.getKeyStroke(KeyEvent.VK_K, 0), "draw", strokeTools.draw);
        bind(this, KeyStroke.getKeyStroke(KeyEvent.VK_L, 0), "laser", strokeTools.laser);
        bind(this, KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0), "delete", delete);
        bind(this, KeyStroke.getKeyStroke(KeyEvent.VK_BACK_SPACE, 0), "delete", delete);
        bind(this, KeyStroke.getKeyStroke(KeyEvent.VK_R, InputEvent.CTRL_DOWN_MASK), "renumber", renumber);
        bind(this, KeyStroke.getKeyStroke(KeyEvent.VK_N, 0), "number", number);
        bind(this, KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, InputEvent.SHIFT_DOWN_MASK), "clear", clear);
        bind(this, KeyStroke.getKeyStroke(KeyEvent.VK_ESCAPE, 0), "escape", PaneControls.action("escape", "escape", null, this::escape));
    }

    /** @return the actions for the window's Garment menu, in order (null: a separator) */
    public List<Action> menuActions() {
        List<Action> out = new ArrayList<>(List.of(wrap, fromCloth, refine, relax, strainMaps.edge, strainMaps.area));
        out.add(null);
        out.addAll(List.of(strokeTools.draw, strokeTools.laser, delete, number, renumber, clear));
        out.add(null);
        out.addAll(controls.menuActions());
        out.add(null);
        out.addAll(boneEdit.menuActions());
        return out;
    }

    /** @return the 3D view */
    public View3DPanel view() {
        return view;
    }

    /**
     * Shows a new body with its strokes; drops the garment and the strokes of the old one.
     *
     * @param loaded  the body
     * @param file    its OBJ (for its bones sidecar), or null for the embedded default
     * @param onBody  strokes on it, stroke k + 1 at index k (#P*3); may be empty
     */
    public void setBody(Body loaded, Path file, List<float[]> onBody) {
        cancelWrap();
        relax.setOn(false);
        show(new Scene(loaded, file, null, StrokeSet.ofBody(onBody)));
    }

    /**
     * What a wrap or another body replaces, by reference (the garment's own edits restore its state).
     *
     * @param body     the body
     * @param bodyFile its OBJ, or null for the embedded default
     * @param garment  the garment on it, or null
     * @param strokes  the strokes of the 3D view
     */
    record Scene(Body body, Path bodyFile, Garment garment, StrokeSet strokes) {
    }

    /** @return the scene now */
    Scene scene() {
        return new Scene(body, bodyFile, garment, strokes());
    }

    /**
     * Shows a scene without posting an edit (a new body, an undo or redo); relaxation and wraps have
     * stopped before.
     *
     * @param s the scene
     */
    void show(Scene s) {
        garment = s.garment();
        if (s.body() != body) {
            body = s.body();
            bodyFile = s.bodyFile();
            editing.setBody(body, s.strokes(), strokeTools.laserOn(), strokeTools.isOn());
            controls.setBody(body);
        } else {
            editing.show(s.strokes(), null);
        }
        shown.show(garment);
        controls.setGarment(garment);
        status.garment("");
        if (garment != null) showQuality(garment.quality());
        updateActions();
    }

    /**
     * Shows a saved scene (a project opened): stops a wrap and the relaxation and shows it with its
     * bones, posting no edit.
     *
     * @param s     the scene
     * @param saved its bones, or null for the body's own (sidecar, else fitted) when needed
     */
    void open(Scene s, BoneSet saved) {
        cancelWrap();
        relax.setOn(false);
        bones.use(s.body(), saved);
        show(s);
    }

    /**
     * @param b    a body
     * @param file its OBJ, or null for the embedded default
     * @return its bones as Wrap uses them (edited ones included)
     */
    BoneSet bonesFor(Body b, Path file) {
        return bones.bonesFor(b, file);
    }

    /** @return the bone editing controls */
    BoneControls boneControls() {
        return boneEdit;
    }

    /** @return the bones found for the body shown, or null when none were needed yet */
    BoneSet bonesNow() {
        return bones.known(body);
    }

    /** @return the toggles a project saves: the strain maps and refinement by name, and the growth mode's ({@code growFlat}) */
    java.util.Map<String, ToggleAction> projectToggles() {
        return java.util.Map.of("strainMap", strainMaps.edge, "areaStrainMap", strainMaps.area, "refine", refine, "growFlat", fromCloth);
    }

    private StrokeTool3D.Cloth clothNow() {
        return garment == null ? null : new StrokeTool3D.Cloth(garment.positions(), garment.tri());
    }

    /** @return the strokes drawn in the 3D view */
    public StrokeSet strokes() {
        return editing.strokes();
    }

    /**
     * Replaces the strokes (an undoable edit of them).
     *
     * @param set     the new strokes
     * @param message what happened, for the status bar, or null
     */
    public void setStrokes(StrokeSet set, String message) {
        editing.edit("Edit strokes", set, message);
    }

    /**
     * Posts one undoable edit of the garment: from {@code before} to the garment as it is now (a drag
     * or a pin click records a snapshot when it starts and calls this when it ends). Nothing without a
     * garment, or when nothing changed.
     *
     * @param presentationName what the edit did, for the Edit menu ("Drag cloth", "Pin")
     * @param before           the garment's {@link Garment#snapshot()} before the edit
     */
    void recordGarmentChange(String presentationName, Garment.Snapshot before) {
        if (garment != null && before.model() == garment.model()) history.garment(presentationName, garment, before);
    }

    /** @return the garment on the body, or null */
    Garment garment() {
        return garment;
    }

    /** @return the window's edit history */
    public EditHistory history() {
        return history.history();
    }

    /** Before an undo or redo: none while a wrap runs; a relaxation run ends (and becomes an edit) first. */
    private String beforeUndo() {
        if (wrapper.running()) return "Wait for the wrap to finish, or cancel it (Esc), before undoing";
        if (relax.isOn()) relax.setOn(false);
        return null;
    }

    /** An undo or redo put a garment back as it was: show it, with its figures and the cloth strokes on it. */
    private void restored(Garment g) {
        if (g != garment) return;
        shown.show(g);
        controls.setGarment(g);
        editing.show(strokes(), null);
        showQuality(g.quality());
    }

    private void escape() {
        if (wrapper.running()) {
            wrapper.cancel();
            return;
        }
        editing.escape();
    }

    /** The stroke tool's choice changed (Draw, Laser, or off). */
    private void setDrawing(boolean on, boolean laserMode) {
        editing.setLaser(laserMode);
        editing.setDrawing(on, laserMode);
        controls.drawing(on);
    }

    /**
     * Starts a wrap (does nothing while one runs): the editor's pattern with body strokes 1..n, or,
     * with strokes on the garment, those cloth strokes as the pattern's strokes (wrap again, Fig. 3).
     * Bad strokes are refused with a one-line message and change nothing.
     *
     * @return the running task, or null when none was started
     */
    public javax.swing.SwingWorker<WrapResult, ?> wrap() {
        return wrapper.start();
    }

    /** Shows a garment (or none) with strokes, posting no edit; relaxes it when Relax is on (a wrap ended). */
    private void put(Garment g, StrokeSet set) {
        garment = g;
        shown.show(g);
        controls.setGarment(g);
        editing.show(set, null);
        status.garment("");
        if (g != null) showQuality(g.quality());
        updateActions();
        if (relax.isOn() && g != null) setRelaxing(true);
    }

    /** @return the garment's figures as the status bar shows them */
    static String qualityText(ClothQuality q, long wrapMillis) {
        return String.format(Locale.ROOT, "inside %d, crossing %d, flipped %d, NaN %d, strain max %.1f%% mean %.2f%%, wrap %.2f s",
                q.penetratingVertices(), q.crossingEdges(), q.flippedTriangles(), q.nanVertices(),
                100 * q.edgeStrainMax(), 100 * q.edgeStrainMean(), wrapMillis / 1000.0);
    }

    private void showQuality(ClothQuality q) {
        if (garment != null) status.garment(qualityText(q, garment.result().millis()), q.meetsBars());
    }

    /** @return whether the strain legend is drawn over the view (a strain map on, and a garment) */
    boolean strainLegendShown() {
        return shown.legendShown();
    }

    /** @return the drag and pin tools */
    DragControls dragControls() {
        return controls;
    }

    /** @return the garment's quality figures as last measured, or null without a garment */
    public ClothQuality quality() {
        return garment == null ? null : garment.quality();
    }

    /** Cancels a running wrap (as the Cancel button does). */
    public void cancelWrap() {
        wrapper.cancel();
    }

    /** @return whether a wrap is running */
    public boolean wrapping() {
        return wrapper.running();
    }

    private void setRelaxing(boolean on) {
        boolean was = shown.stopRelaxing();
        if (!on || garment == null) {
            // the message that it runs would stay behind
            if (was && status.message().startsWith(RELAXING)) status.show("Relaxation stopped");
            return;
        }
        shown.startRelaxing(garment, () -> {
            if (strokes().count(Surface.CLOTH) > 0) editing.show(strokes(), null);
        }, this::showQuality);
        status.show(RELAXING + " (Ctrl+Space stops)");
    }

    /** Stops the relaxation and a running wrap (the window closes). */
    public void shutDown() {
        wrapper.shutDown();
        shown.stopRelaxing();
        controls.shutDown();
    }

    private void updateActions() {
        boolean idle = !wrapper.running();
        boolean again = garment != null && strokes().count(Surface.CLOTH) > 0;
        wrap.putValue(Action.NAME, again ? "Wrap again" : "Wrap");
        wrap.setEnabled(idle && body != null);
        boolean selected = editing.hasSelection();
        delete.setEnabled(selected);
        number.setEnabled(selected);
        relax.setEnabled(idle && garment != null);
    }

}
