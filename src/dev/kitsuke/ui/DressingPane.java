package dev.kitsuke.ui;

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
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.function.DoubleSupplier;
import java.util.function.Supplier;
import javax.swing.Action;
import javax.swing.JPanel;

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

    private final transient DressingActions actions;
    private final transient StrainToggles strainMaps;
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
        actions = new DressingActions(this, editing, status, history);
        strainMaps = new StrainToggles(shown);
        controls = new DragControls(view, status, shown, actions.strokes, new DragControls.Host() {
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
                editing.clothMoved();
            }
        });
        wrapper = new WrapRunner(this, status, shown, bones, history, new WrapRunner.Host() {
            @Override
            public Scene scene() {
                return DressingPane.this.scene();
            }

            @Override
            public WrapRunner.Settings settings() {
                return new WrapRunner.Settings(pattern.get(), edgeLength.getAsDouble(), actions.fromCloth.isOn(), actions.refine.isOn());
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
                () -> shownToggle != null && Boolean.TRUE.equals(shownToggle.getValue(Action.SELECTED_KEY)), actions.strokes, controls.tools(),
                () -> controls.drawing(false));
        controls.yieldTo(boneEdit::isOn);
        add(actions.toolBar(controls, strainMaps, boneEdit, extra), BorderLayout.NORTH);
        add(view, BorderLayout.CENTER);
        actions.bindKeys(this, this::escape);
        controls.bindKeys(this);
        boneEdit.bindKeys(this);
        view.addClickListener(e -> editing.select(e.getX(), e.getY()));
        updateActions();
    }

    /** @return the actions for the window's Garment menu, in order (null: a separator) */
    public List<Action> menuActions() {
        return actions.menuActions(strainMaps, controls, boneEdit);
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
        actions.relax.setOn(false);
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
            editing.setBody(body, s.strokes(), actions.strokes.laserOn(), actions.strokes.isOn());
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
        actions.relax.setOn(false);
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
        return java.util.Map.of("strainMap", strainMaps.edge, "areaStrainMap", strainMaps.area, "refine", actions.refine, "growFlat", actions.fromCloth);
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
        if (actions.relax.isOn()) actions.relax.setOn(false);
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
    void setDrawing(boolean on, boolean laserMode) {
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
        if (actions.relax.isOn() && g != null) setRelaxing(true);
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

    /** @param on whether the relaxation runs (Relax) */
    void setRelaxing(boolean on) {
        boolean was = shown.stopRelaxing();
        if (!on || garment == null) {
            // the message that it runs would stay behind
            if (was && status.message().startsWith(RELAXING)) status.show("Relaxation stopped");
            return;
        }
        shown.startRelaxing(garment, editing::clothMoved, this::showQuality, () -> history.relaxing(() -> actions.relax.setOn(false)));
        status.show(RELAXING + " (Ctrl+Space stops)");
    }

    /** Starting over (File &gt; New): no tool of this pane stays pressed (Draw, Laser, Edit bones; Drag and Pin go with the garment). */
    void toolsOff() {
        actions.strokes.off();
        if (boneEdit.edit.isOn()) boneEdit.edit.setOn(false);
    }

    /** Stops the relaxation and a running wrap (the window closes). */
    public void shutDown() {
        wrapper.shutDown();
        controls.shutDown();
        shown.shutDown();
    }

    private void updateActions() {
        actions.update(!wrapper.running(), body != null, garment != null, garment != null && strokes().count(Surface.CLOTH) > 0, editing.hasSelection());
    }
}
