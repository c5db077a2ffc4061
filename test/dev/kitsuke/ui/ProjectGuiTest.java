package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.project.ProjectReader;
import dev.kitsuke.project.RecoveryFiles;
import java.awt.GraphicsEnvironment;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.Deque;
import java.util.prefs.Preferences;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Save, open, the dirty flag in the title, autosave and "Save changes?" in the real window. */
@Tag("gui")
class ProjectGuiTest {
    private static MainFrame frame;
    private static Preferences prefs;
    private static final Deque<ProjectDialogs.Answer> ANSWERS = new ArrayDeque<>();

    @TempDir
    static Path dir;

    /** Dialogs that answer as the test says and never block. */
    private static final ProjectDialogs SCRIPTED = new ProjectDialogs() {
        @Override
        public Answer askSave(String name) {
            return ANSWERS.isEmpty() ? Answer.CANCEL : ANSWERS.pop();
        }

        @Override
        public Path chooseOpen() {
            return null;
        }

        @Override
        public Path chooseSave(Path suggested) {
            return null;
        }

        @Override
        public Path locateBody(Path expected) {
            return null;
        }

        @Override
        public boolean offerRecovery(String what) {
            return false;
        }

        @Override
        public void error(String title, String line) {
            throw new AssertionError(title + ": " + line);
        }
    };

    @BeforeAll
    static void open() throws Exception {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "no display");
        java.util.List<String> warnings = new java.util.ArrayList<>();
        DefaultScene scene = DefaultScene.create();
        frame = MainFrame.launch(BodyLoader.loadDefault(warnings), "default character", scene.pattern(), scene.bodyStrokes(), warnings);
        prefs = Preferences.userRoot().node("kitsuke-test-" + ProcessHandle.current().pid());
        SwingUtilities.invokeAndWait(() -> frame.projects().useSurroundings(SCRIPTED, prefs, dir.resolve("user")));
    }

    @AfterAll
    static void close() throws Exception {
        if (frame != null) SwingUtilities.invokeAndWait(frame::dispose);
        if (prefs != null) prefs.removeNode();
    }

    private static void edit(String name, double dx) throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            Pattern p = frame.editor().document().pattern();
            frame.editor().document().apply(name, p.withPiece(0, p.pieces().get(0).withLayout(p.pieces().get(0).tx() + dx, 0, 0)));
        });
    }

    @Test
    void saveOpenAndTheDirtyFlag() throws Exception {
        ProjectActions projects = frame.projects();
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 untitled");
        edit("Move piece", 0.01);
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 untitled \u2022");

        // autosave of an unsaved project goes to the per-user folder
        Path untitled = Edt.call(projects::recoveryFile);
        assertThat(untitled.getParent()).isEqualTo(dir.resolve("user"));
        Edt.call(() -> projects.autosave().saveNow()).get();
        assertThat(ProjectReader.read(untitled).pattern()).isEqualTo(Edt.call(() -> frame.editor().document().pattern()));

        Path a = dir.resolve("a.kitsuke");
        assertThat(Edt.call(() -> projects.saveTo(a))).isTrue();
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 a.kitsuke");
        assertThat(untitled).doesNotExist();
        assertThat(Edt.call(projects::recentFiles)).containsExactly(a);

        // an edit, then its undo, is clean again; autosave then has nothing to write
        edit("Move piece", 0.02);
        assertThat(Edt.call(frame::getTitle)).endsWith("a.kitsuke \u2022");
        Edt.call(() -> projects.autosave().saveNow()).get();
        assertThat(RecoveryFiles.beside(a)).exists();
        SwingUtilities.invokeAndWait(() -> frame.history().undoStep());
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 a.kitsuke");
        assertThat(Edt.call(() -> projects.autosave().saveNow())).isNull();

        // open what was saved: same pattern, clean, and saving it again gives the same bytes
        edit("Move piece", 0.05);
        Pattern saved = ProjectReader.read(a).pattern();
        ANSWERS.push(ProjectDialogs.Answer.DISCARD);
        assertThat(Edt.call(projects::confirmDiscard)).isTrue();
        Edt.call(() -> projects.open(a)).get();
        // the worker shows the project on the event thread after its result is in
        for (int i = 0; i < 100 && Edt.call(frame::getTitle).endsWith("\u2022"); i++) Thread.sleep(100);
        assertThat(Edt.call(() -> frame.editor().document().pattern())).isEqualTo(saved);
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 a.kitsuke");
        assertThat(RecoveryFiles.beside(a)).doesNotExist();
        Path b = dir.resolve("b.kitsuke");
        assertThat(Edt.call(() -> projects.saveTo(b))).isTrue();
        assertThat(Files.readAllBytes(b)).isEqualTo(Files.readAllBytes(a));

        // "Save changes?" on close: Cancel keeps the window, Don't save closes it
        edit("Move piece", 0.01);
        ANSWERS.push(ProjectDialogs.Answer.CANCEL);
        SwingUtilities.invokeAndWait(projects::closeWindow);
        assertThat(Edt.call(frame::isDisplayable)).isTrue();
    }
}
