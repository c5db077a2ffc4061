package dev.kitsuke.ui;

import com.formdev.flatlaf.FlatDarkLaf;
import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.project.RecoveryFiles;
import dev.kitsuke.render.PngCapture;
import dev.kitsuke.ui.editor.PatternEditor;
import dev.kitsuke.ui.undo.EditHistory;
import dev.kitsuke.ui.undo.StateEdit;
import dev.kitsuke.ui.view3d.View3DPanel;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.awt.BorderLayout;
import java.awt.Dimension;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutionException;
import java.util.prefs.Preferences;
import javax.swing.Action;
import javax.swing.JFrame;
import javax.swing.JOptionPane;
import javax.swing.JSplitPane;
import javax.swing.KeyStroke;
import javax.swing.SwingWorker;

/**
 * Kitsuke's window: the 3D view on the left, the 2D pattern editor on the right, a menu bar, a
 * toolbar and a status bar. One {@link EditHistory} holds the edits of both panes (Edit > Undo, Redo).
 */
public final class MainFrame extends JFrame {
    private static final long serialVersionUID = 1L;

    private final View3DPanel view3d;
    private final PatternEditor editor;
    private final StatusBar status = new StatusBar();
    private final transient EditHistory history = new EditHistory();
    private final JSplitPane split;
    private final transient WindowMenus menus = new WindowMenus(this);
    private transient Body body;
    private transient Path bodyFile;
    private String bodyName;
    private boolean bonesShown;
    private final DressingPane dressing;
    private final transient ExportActions exports;
    private final transient ProjectActions projects;

    /**
     * Builds the window (not yet shown) on a body and a pattern.
     *
     * @param body     the character's body, metres
     * @param bodyName what to call it in the status bar
     * @param pattern  the garment pattern shown in the editor
     * @param strokes  correspondence strokes on the body (stroke k + 1 at index k, #P*3 xyz); may be empty
     * @param warnings lines to tell the user about the body (from loading it); may be empty
     */
    public MainFrame(Body body, String bodyName, Pattern pattern, List<float[]> strokes, List<String> warnings) {
        super("Kitsuke");
        view3d = View3DPanel.open();
        editor = new PatternEditor(pattern);
        editor.useUndoManager(history);
        history.addReporter(status::show);
        // an error or warning is about the scene before: once anything is edited it no longer holds
        history.addChangeListener(e -> status.clearAlarm());
        dressing = new DressingPane(view3d, status, () -> editor.document().pattern(), () -> editor.meshOverlay().edgeLength(),
                List.of(menus.wireframe, menus.bones), history);
        exports = new ExportActions(this, dressing, () -> editor.document().pattern(), status);
        projects = new ProjectActions(this, Preferences.userNodeForPackage(MainFrame.class), RecoveryFiles.userDirectory());
        // closing asks "Save changes?" first
        setDefaultCloseOperation(JFrame.DO_NOTHING_ON_CLOSE);
        FocusReturn focusReturn = FocusReturn.install(this);
        addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosing(WindowEvent e) {
                projects.closeWindow();
            }

            @Override
            public void windowClosed(WindowEvent e) {
                projects.closed();
                focusReturn.uninstall();
                dressing.shutDown();
                view3d.dispose();
            }
        });
        setJMenuBar(menus.menuBar(projects.menuItems(), exports.menu(), editor.editMenu(), dressing.menuActions()));
        // the Edit menu's Redo has Ctrl+Shift+Z; Ctrl+Y works from anywhere in the window too
        getRootPane().getInputMap(javax.swing.JComponent.WHEN_IN_FOCUSED_WINDOW)
                .put(KeyStroke.getKeyStroke(KeyEvent.VK_Y, InputEvent.CTRL_DOWN_MASK), "redo");
        getRootPane().getActionMap().put("redo", PaneControls.action("Redo", "Redo", null, history::redoStep));
        split = new JSplitPane(JSplitPane.HORIZONTAL_SPLIT, dressing, editor);
        split.setResizeWeight(0.5);
        split.setContinuousLayout(true);
        getContentPane().add(menus.toolBar(), BorderLayout.NORTH);
        getContentPane().add(split, BorderLayout.CENTER);
        getContentPane().add(status, BorderLayout.SOUTH);
        setSize(new Dimension(1280, 820));
        setLocationByPlatform(true);
        editor.fitToPattern();
        showBody(body, bodyName, warnings);
        dressing.setBody(body, null, strokes);
        projects.updateTitle();
        if (view3d.unavailableReason() != null) status.error("3D view unavailable: " + view3d.unavailableReason());
    }

    /**
     * Sets the look and feel, builds the window on the event thread and shows it.
     *
     * @param body     the character's body, metres
     * @param bodyName what to call it
     * @param pattern  the garment pattern
     * @param strokes  correspondence strokes on the body; may be empty
     * @param warnings lines to tell the user about the body
     * @return the window, shown
     * @throws java.lang.reflect.InvocationTargetException when building it fails
     * @throws InterruptedException                        when interrupted while waiting for the event thread
     */
    public static MainFrame launch(Body body, String bodyName, Pattern pattern, List<float[]> strokes, List<String> warnings)
            throws java.lang.reflect.InvocationTargetException, InterruptedException {
        MainFrame[] frame = new MainFrame[1];
        javax.swing.SwingUtilities.invokeAndWait(() -> {
            FlatDarkLaf.setup();
            MenuCheckIcon.install();
            frame[0] = new MainFrame(body, bodyName, pattern, strokes, warnings);
            frame[0].setVisible(true);
            frame[0].split.setDividerLocation(0.5);
        });
        SolverWarmUp.startOnce();
        return frame[0];
    }

    /** @return the 3D view (left pane) */
    public View3DPanel view3d() {
        return view3d;
    }

    /** @return the left pane: the 3D view with its tool bar, strokes, Wrap and the garment */
    public DressingPane dressing() {
        return dressing;
    }

    /** @return the pattern editor (right pane) */
    public PatternEditor editor() {
        return editor;
    }

    /** @return the body shown now */
    public Body body() {
        return body;
    }

    /**
     * @return the window's edit history (both panes; listeners are told after every edit, undo and redo:
     *         the window has unsaved changes while {@link EditHistory#lastEdit()} is not the edit it was
     *         saved after)
     */
    public EditHistory history() {
        return history;
    }

    /** @return File &gt; Export's actions */
    ExportActions exports() {
        return exports;
    }

    /** @return the File menu's project commands (New, Open, Save, recent files, autosave) */
    public ProjectActions projects() {
        return projects;
    }

    /**
     * At the start of the application: offers back work an earlier run left unsaved.
     *
     * @return whether it is being recovered
     */
    public boolean offerRecovery() {
        return projects.offerRecovery();
    }

    /** @return the status bar */
    public StatusBar status() {
        return status;
    }

    /** @return the split pane holding the two views */
    public JSplitPane split() {
        return split;
    }

    private void showBody(Body loaded, String name, List<String> warnings) {
        body = loaded;
        bodyName = name;
        setTitle("Kitsuke \u2014 " + name);
        TriMesh mesh = loaded.mesh();
        view3d.setBody(mesh);
        float[] b = mesh.bounds(new float[6]);
        status.info(String.format(Locale.ROOT, "%s, %.2f m tall", name, b[4] - b[1]),
                String.format(Locale.ROOT, "%s: %,d vertices, %,d triangles, %.2f m tall", name, mesh.vertexCount(), mesh.triangleCount(), b[4] - b[1]));
        if (!warnings.isEmpty()) {
            status.show(warnings.get(0) + (warnings.size() > 1 ? " (+" + (warnings.size() - 1) + " more)" : ""));
        }
    }

    /**
     * Writes the 3D view as shown (frame and stroke numbers) to a PNG; a failure is one line in the
     * status bar, and an older file is then left as it was.
     *
     * @param file the PNG to write
     * @return whether it was written
     */
    public boolean saveViewPng(Path file) {
        BufferedImage img = view3d.capture();
        if (img == null) {
            status.error("No 3D view to save" + (view3d.unavailableReason() != null ? " (3D view unavailable)" : " yet"));
            return false;
        }
        try {
            PngCapture.write(img, file);
            status.show("Saved " + file);
            return true;
        } catch (java.io.IOException e) {
            status.error(FailureLines.writing(file, e));
            return false;
        }
    }

    /**
     * Loads a body in the background and shows it; a bad file is reported in the status bar and
     * a dialog, in one line, and changes nothing.
     *
     * @param file the OBJ file
     * @return the loading task, done when the body is shown or the error reported
     */
    public SwingWorker<Body, Void> openBody(Path file) {
        status.show("Loading " + file.getFileName() + "\u2026");
        List<String> warnings = new ArrayList<>();
        DressingPane.Scene before = dressing.scene();
        Garment[] moved = new Garment[1];
        SwingWorker<Body, Void> worker = new SwingWorker<>() {
            @Override
            protected Body doInBackground() {
                Body b = BodyLoader.load(file, LengthUnit.AUTO, warnings);
                if (before.garment() != null) {
                    javax.swing.SwingUtilities.invokeLater(() -> status.show("Moving the garment onto " + file.getFileName() + "\u2026"));
                    moved[0] = GarmentMove.onto(before.garment(), before.body(), b, bonesOf(file, b));
                }
                return b;
            }

            @Override
            protected void done() {
                try {
                    Body loaded = get();
                    Opened from = new Opened(bodyName, dressing.scene());
                    // the strokes say where the garment goes: they come along as it does, so Wrap works at once
                    // (those on the screen now: the user may have drawn more while the body loaded)
                    DressingPane.Scene now = dressing.scene();
                    StrokeSet strokes = GarmentMove.strokesOnto(now.strokes(), now.body(), loaded, moved[0] != null);
                    bodyFile = file;
                    showBody(loaded, file.getFileName().toString(), warnings);
                    setBonesShown(bonesShown);
                    dressing.setBody(loaded, file, List.of());
                    dressing.show(new DressingPane.Scene(loaded, file, moved[0], strokes));
                    status.show(GarmentMove.opened(file, moved[0] != null, strokes.count(Surface.BODY), warnings));
                    history.addEdit(new StateEdit<>("Open body " + file.getFileName(), from, new Opened(bodyName, dressing.scene()), MainFrame.this::show));
                } catch (ExecutionException e) {
                    String line = FailureLines.reading(file.toString(), e.getCause());
                    status.error(line);
                    JOptionPane.showMessageDialog(MainFrame.this, line, "Cannot open body", JOptionPane.ERROR_MESSAGE);
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        worker.execute();
        return worker;
    }

    /**
     * Shows a body with its scene and bones, as opening a project does (no edit is posted).
     *
     * @param loaded   the body
     * @param name     what to call it
     * @param warnings lines about it, for the status bar
     * @param scene    the scene on it
     * @param saved    its bones, or null for its own (sidecar, else fitted)
     */
    void showScene(Body loaded, String name, List<String> warnings, DressingPane.Scene scene, BoneSet saved) {
        bodyFile = scene.bodyFile();
        showBody(loaded, name, warnings);
        // the pane takes the saved bones first: the bones shown are its own
        dressing.open(scene, saved);
        setBonesShown(bonesShown);
    }

    /** @return what the body shown is called (its file name, or "default character") */
    String bodyName() {
        return bodyName;
    }

    /** @return the window's own toggles a project saves, by name */
    java.util.Map<String, ToggleAction> projectToggles() {
        return java.util.Map.of("wireframe", menus.wireframe, "bones", menus.bones);
    }

    /** A body file's bones: its sidecar, else fitted, else none (worker thread). */
    private static BoneSet bonesOf(Path file, Body b) {
        try {
            return BoneSet.loadOrFit(file, b, new ArrayList<>());
        } catch (BadInputException e) {
            return BoneSet.none();
        }
    }

    /** A body shown with its name, and the scene on it. */
    private record Opened(String name, DressingPane.Scene scene) {
    }

    /** Shows a body and its scene again (undo, redo of opening a body). */
    private void show(Opened o) {
        bodyFile = o.scene().bodyFile();
        showBody(o.scene().body(), o.name(), List.of());
        setBonesShown(bonesShown);
        dressing.show(o.scene());
    }

    /** @param on whether the 3D view draws the edges of the body and the cloth */
    void setWireframe(boolean on) {
        if (view3d.renderer() == null) return;
        view3d.renderer().setWireframe(on);
        view3d.requestFrame();
    }

    /**
     * Shows or hides the body's bones: those of its sidecar ({@code NAME.bones.json} beside the OBJ)
     * when there is one, else bones fitted to the body (the default body's are fitted).
     *
     * @param on whether to show them
     */
    public void setBonesShown(boolean on) {
        bonesShown = on;
        menus.bones.putValue(Action.SELECTED_KEY, on);
        if (view3d.renderer() == null) return;
        if (!on) {
            view3d.renderer().setBones(null);
            view3d.requestFrame();
            return;
        }
        Body of = body;
        Path file = bodyFile;
        List<String> warnings = new ArrayList<>();
        new SwingWorker<BoneSet, Void>() {
            @Override
            protected BoneSet doInBackground() {
                // the pane's bones, which Wrap uses and may have been edited
                return dressing.bonesFor(of, file);
            }

            @Override
            protected void done() {
                if (!bonesShown || body != of) return;
                try {
                    List<Bone> list = get().bones();
                    float[] capsules = new float[list.size() * 7];
                    for (int i = 0; i < list.size(); i++) {
                        Bone b = list.get(i);
                        System.arraycopy(new float[] {b.ax(), b.ay(), b.az(), b.bx(), b.by(), b.bz(), b.radius()}, 0, capsules, 7 * i, 7);
                    }
                    view3d.renderer().setBones(capsules);
                    view3d.requestFrame();
                    status.show(warnings.isEmpty() ? list.size() + " bones" : warnings.get(0));
                } catch (ExecutionException e) {
                    status.error(FailureLines.reading(file == null ? "bones" : BoneSet.sidecarFor(file).toString(), e.getCause()));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }
}
