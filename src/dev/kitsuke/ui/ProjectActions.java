package dev.kitsuke.ui;

import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.project.BodyRef;
import dev.kitsuke.project.Project;
import dev.kitsuke.project.ProjectWriter;
import dev.kitsuke.project.RecoveryFiles;
import dev.kitsuke.project.RecoveryLock;
import dev.kitsuke.project.Settings;
import dev.kitsuke.wrap.StrokeSet;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.prefs.Preferences;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;
import javax.swing.SwingWorker;
import javax.swing.undo.UndoableEdit;

/**
 * The File menu's project commands: New, Open, Open Recent, Save, Save As; the dirty flag in the
 * title ("Kitsuke — shirt.kitsuke •"), "Save changes?" before New, Open and closing, and autosave to a
 * recovery file, offered back at the next start. The window is clean while the edit history's last
 * edit is the one it was saved after. Projects are read in the background by {@link ProjectLoader}.
 */
public final class ProjectActions {
    /** The mark the title gets while there are unsaved changes. */
    static final String DIRTY_MARK = " \u2022";

    private final MainFrame frame;
    private Path userDirectory;
    private final ProjectState state = new ProjectState();
    private final Autosaver autosave;
    private ProjectDialogs dialogs;
    private Path file;
    private UndoableEdit savedAt;
    /** Unsaved changes that are not in the history (a recovered project, a body file found elsewhere, a save during Relax). */
    private boolean forcedDirty;
    /** The recovery file this window took over from a recovered unsaved project, or null. */
    private Path adoptedRecovery;
    /** This window's hold on the recovery file it autosaves to (or recovered from). */
    private final RecoveryLock lock = new RecoveryLock();
    private final RecentProjects recent;
    private final ProjectLoader loader;
    final Action newProject = action("New", "Start over on the default character and T-shirt",
            KeyStroke.getKeyStroke(KeyEvent.VK_N, InputEvent.CTRL_DOWN_MASK), this::newProject);
    final Action open = action("Open\u2026", "Open a project (.kitsuke)",
            KeyStroke.getKeyStroke(KeyEvent.VK_O, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK), this::chooseOpen);
    final Action save = action("Save", "Save the project", KeyStroke.getKeyStroke(KeyEvent.VK_S, InputEvent.CTRL_DOWN_MASK), this::save);
    final Action importPattern = action("Import pattern\u2026",
            "Start a project on this body from a sewing pattern: a FreeSewing SVG, a GarmentCode JSON or another project's pattern",
            KeyStroke.getKeyStroke(KeyEvent.VK_I, InputEvent.CTRL_DOWN_MASK), this::chooseImport);
    final Action saveAs = action("Save As\u2026", "Save the project to another file",
            KeyStroke.getKeyStroke(KeyEvent.VK_S, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK), this::saveAs);

    /**
     * @param frame         the window
     * @param prefs         where recent files are remembered
     * @param userDirectory where recovery files of unsaved projects go
     */
    ProjectActions(MainFrame frame, Preferences prefs, Path userDirectory) {
        this.frame = frame;
        this.userDirectory = userDirectory;
        dialogs = ProjectDialogs.swing(frame, prefs);
        autosave = new Autosaver(new Autosaver.Source() {
            @Override
            public Object version() {
                // work under way (a Relax run) changes with every tick
                return frame.history().pending() != null ? new Object() : frame.history().lastEdit();
            }

            @Override
            public boolean dirty() {
                return isDirty();
            }

            @Override
            public Project gather(Path target) throws IOException {
                return state.gather(frame, target);
            }
        }, this::recoveryFile, frame.status()::error, lock);
        frame.history().addChangeListener(e -> updateTitle());
        recent = new RecentProjects(prefs, f -> {
            if (confirmDiscard()) open(f);
        });
        loader = new ProjectLoader(frame.status(), () -> dialogs, this::shown, recent::forget);
        autosave.start();
    }

    /**
     * Asks and remembers elsewhere (tests answer in place of the user, and keep the user's recent files and
     * recovery folder out of it).
     *
     * @param d             the dialogs to ask through
     * @param p             where recent files are remembered
     * @param userDirectory where recovery files of unsaved projects go
     */
    void useSurroundings(ProjectDialogs d, Preferences p, Path userDirectory) {
        dialogs = d;
        this.userDirectory = userDirectory;
        recent.use(p);
    }

    /** @return the menu items, in order (null: a separator) */
    List<JMenuItem> menuItems() {
        List<JMenuItem> out = new ArrayList<>(List.of(new JMenuItem(newProject), new JMenuItem(open), recent.menu(), new JMenuItem(importPattern),
                new JMenuItem(save), new JMenuItem(saveAs)));
        out.add(null);
        return out;
    }

    /** @return the project file, or null while it was never saved */
    public Path file() {
        return file;
    }

    /** @return whether there are unsaved changes */
    public boolean isDirty() {
        return forcedDirty || frame.history().lastEdit() != savedAt || frame.history().pending() != null;
    }

    /** @return this window's recovery file: beside the project, or in the per-user folder */
    Path recoveryFile() {
        if (file != null) return RecoveryFiles.beside(file);
        return adoptedRecovery != null ? adoptedRecovery : RecoveryFiles.untitled(userDirectory, ProcessHandle.current().pid());
    }

    /** @return the autosave, for tests to run at once */
    Autosaver autosave() {
        return autosave;
    }

    /**
     * Sets the title: the project's file name (the body's name while it was never saved), with
     * {@link #DIRTY_MARK} while there are unsaved changes.
     */
    void updateTitle() {
        frame.setTitle("Kitsuke \u2014 " + (file == null ? frame.bodyName() : file.getFileName()) + (isDirty() ? DIRTY_MARK : ""));
    }

    private String name() {
        return file == null ? "the untitled project" : file.getFileName().toString();
    }

    /**
     * Saves to the project file, or asks for one when there is none.
     *
     * @return whether it was saved
     */
    public boolean save() {
        return file == null ? saveAs() : saveTo(file);
    }

    /**
     * Asks for a file and saves there.
     *
     * @return whether it was saved
     */
    public boolean saveAs() {
        Path f = dialogs.chooseSave(file != null ? file : Path.of(System.getProperty("user.home"), "untitled.kitsuke"));
        return f != null && saveTo(ProjectDialogs.withExtension(f));
    }

    /**
     * Saves the window's state to a file, atomically; a failure is one line in the status bar and a
     * dialog, and the file is then as it was.
     *
     * @param target the project file
     * @return whether it was saved
     */
    public boolean saveTo(Path target) {
        Path f = target.toAbsolutePath().normalize();
        Project p;
        try {
            p = state.gather(frame, f);
        } catch (IOException e) {
            // the body file, read for its hash, is what failed
            return saveFailed(f + ": cannot save (" + FailureLines.reading(FailureLines.fileOf(e, "the body file"), e) + ")");
        } catch (RuntimeException e) {
            return saveFailed(FailureLines.writing(f, e));
        }
        try {
            ProjectWriter.write(p, f);
        } catch (IOException | RuntimeException e) {
            return saveFailed(FailureLines.writing(f, e));
        }
        dropRecovery();
        file = f;
        RecoveryFiles.deleteOwn(recoveryFile(), lock);
        markClean();
        recent.remember(f);
        frame.status().show("Saved " + f);
        return true;
    }

    private boolean saveFailed(String line) {
        frame.status().error(line);
        dialogs.error("Cannot save", line);
        return false;
    }

    private void markClean() {
        savedAt = frame.history().lastEdit();
        // saved while a Relax run goes on: the file holds the cloth part-way through it, which no step is
        forcedDirty = frame.history().pending() != null;
        autosave.reset();
        updateTitle();
    }

    /** Deletes this window's recovery file: its work is saved or dropped. */
    private void dropRecovery() {
        RecoveryFiles.deleteOwn(recoveryFile(), lock);
        lock.close();
        adoptedRecovery = null;
    }

    /**
     * Asks "Save changes?" when there are unsaved changes, after ending work under way (a Relax run,
     * which becomes its undo step).
     *
     * @return whether to go on (saved, or the changes dropped)
     */
    boolean confirmDiscard() {
        frame.history().endPending();
        if (!isDirty()) return true;
        return switch (dialogs.askSave(name())) {
            case SAVE -> save();
            case DISCARD -> true;
            case CANCEL -> false;
        };
    }

    /** Closes the window after "Save changes?" (File > Quit, the window's close button). */
    void closeWindow() {
        if (confirmDiscard()) frame.dispose();
    }

    /**
     * The window is gone (closed, or disposed by a program): autosave stops, and its recovery file goes,
     * since only a crash should leave one.
     */
    void closed() {
        autosave.stop();
        dropRecovery();
    }

    private void newProject() {
        if (!confirmDiscard()) return;
        DefaultScene scene = DefaultScene.create();
        // starting over turns the garment's toggles off; the view's stay as they are
        Settings fresh = Settings.of(Settings.defaults().edgeLength(), Settings.defaults().growth(),
                Map.of("refine", false, "strainMap", false, "areaStrainMap", false));
        Project p = new Project(BodyRef.defaultBody(), scene.pattern(), StrokeSet.ofBody(scene.bodyStrokes()), null, null, null, fresh);
        loader.show(p, null, null, null, false);
        frame.dressing().toolsOff();
        frame.editor().selectTool("Select");
    }

    private void chooseImport() {
        if (!confirmDiscard()) return;
        Path f = dialogs.choosePattern();
        if (f != null) importPattern(f);
    }

    /**
     * Starts a new, unsaved project on the body shown, its settings and view kept, with the pattern of a
     * file in place of the current one ({@link PatternImport}). A bad file is one line in the status bar
     * and a dialog, and changes nothing. No "Save changes?": ask first.
     *
     * @param f a FreeSewing SVG, a GarmentCode JSON or a project file
     * @return the task, done when the project is shown or the error reported (null when the body file cannot be read)
     */
    public SwingWorker<?, ?> importPattern(Path f) {
        return PatternImport.start(frame.status(), f, userDirectory, target -> state.gather(frame, target), (l, line) -> {
            shown(l, null, null, true);
            // what is left to do before Wrap: stale once anything is edited (sewn, stroked)
            frame.status().hint(line);
        }, line -> {
            frame.status().error(line);
            dialogs.error("Cannot import pattern", line);
        });
    }

    private void chooseOpen() {
        if (!confirmDiscard()) return;
        Path f = dialogs.chooseOpen();
        if (f != null) open(f);
    }

    /**
     * Opens a project in the background (no "Save changes?": ask first). A bad file is one line in the
     * status bar and a dialog, and changes nothing; a missing body file is asked for.
     *
     * @param f the project file
     * @return the loading task, done when the project is shown or the error reported
     */
    public SwingWorker<?, ?> open(Path f) {
        frame.status().show("Opening " + f.getFileName() + "\u2026");
        Path abs = f.toAbsolutePath().normalize();
        return loader.load(abs, abs, null, false);
    }

    /** A project loaded: show it, forget the old history, and take its file as this window's. */
    private void shown(ProjectState.Loaded l, Path asFile, Path readFrom, boolean dirty) {
        dropRecovery();
        ProjectState.apply(frame, l);
        frame.history().discardAllEdits();
        file = asFile;
        boolean recovered = readFrom != null && readFrom.getFileName().toString().endsWith(RecoveryFiles.SUFFIX);
        if (recovered && asFile == null) adoptedRecovery = readFrom;
        // its work lives here now: no other window may offer it, or delete it, while this one is open
        boolean shared = recovered && !lock.hold(readFrom);
        markClean();
        forcedDirty = dirty;
        updateTitle();
        if (asFile != null && !recovered) recent.remember(asFile);
        frame.status().show((recovered ? "Recovered " : asFile == null ? "New project" : "Opened ") + (asFile != null ? asFile : "")
                + (l.warnings().isEmpty() ? "" : " (" + l.warnings().get(0) + ")")
                + (shared ? "; another open window autosaves to the same recovery file: save this work under a name of its own" : ""));
    }

    /** @return the recent projects, newest first */
    List<Path> recentFiles() {
        return recent.files();
    }

    /**
     * At the start: offers back the newest work an earlier run left in a recovery file.
     *
     * @return whether it is being recovered
     */
    boolean offerRecovery() {
        List<Path> found = RecoveryFiles.find(userDirectory, recent.files(), recoveryFile());
        if (found.isEmpty()) return false;
        Path r = found.get(0);
        Path project = RecoveryFiles.projectOf(r);
        String when;
        try {
            when = java.time.format.DateTimeFormatter.ofPattern("yyyy-MM-dd HH:mm")
                    .format(java.nio.file.Files.getLastModifiedTime(r).toInstant().atZone(java.time.ZoneId.systemDefault()));
        } catch (IOException e) {
            when = "earlier";
        }
        String what = (project != null ? project.getFileName().toString() : "an unsaved project") + ", autosaved " + when;
        if (!dialogs.offerRecovery(what)) {
            RecoveryFiles.delete(r);
            return false;
        }
        loader.load(r, project, null, true);
        return true;
    }

    /**
     * Opens a file by its kind, as the File menu would (no "Save changes?": ask first): a body OBJ as File
     * &gt; Open body, an SVG or JSON pattern as Import pattern, anything else as a project. A file that
     * cannot be opened is the same line and dialog as there.
     *
     * @param f the file (named on the command line)
     * @return the task, done when it is shown or the error reported (null when the body file cannot be read)
     */
    public SwingWorker<?, ?> openFile(Path f) {
        String n = f.getFileName().toString().toLowerCase(java.util.Locale.ROOT);
        if (n.endsWith(".obj")) return frame.openBody(f);
        if (n.endsWith(".svg") || n.endsWith(".json")) return importPattern(f);
        return open(f);
    }

    private static Action action(String name, String tip, KeyStroke key, Runnable run) {
        Action a = new AbstractAction(name) {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                run.run();
            }
        };
        a.putValue(Action.SHORT_DESCRIPTION, tip);
        a.putValue(Action.ACCELERATOR_KEY, key);
        return a;
    }
}
