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
import java.util.prefs.Preferences;
import javax.swing.JSpinner;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/** Save, open, the dirty flag in the title, autosave and "Save changes?" in the real window. */
@Tag("gui")
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class ProjectGuiTest {
    private static MainFrame frame;
    private static Preferences prefs;

    @TempDir
    static Path dir;

    /** Dialogs that answer as the test says and never block; an error dialog fails the test. */
    private static final ScriptedDialogs SCRIPTED = new ScriptedDialogs(ProjectDialogs.Answer.CANCEL, true);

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
        GuiFrames.close(frame);
        if (prefs != null) prefs.removeNode();
    }

    private static void edit(String name, double dx) throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            Pattern p = frame.editor().document().pattern();
            frame.editor().document().apply(name, p.withPiece(0, p.pieces().get(0).withLayout(p.pieces().get(0).tx() + dx, 0, 0)));
        });
    }

    @Test
    @Order(1)
    void saveOpenAndTheDirtyFlag() throws Exception {
        ProjectActions projects = frame.projects();
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 default character");
        edit("Move piece", 0.01);
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 default character \u2022");

        // autosave of an unsaved project goes to the per-user folder
        Path untitled = Edt.call(projects::recoveryFile);
        assertThat(untitled.getParent()).isEqualTo(dir.resolve("user"));
        Edt.call(() -> projects.autosave().saveNow()).get();
        assertThat(ProjectReader.read(untitled).pattern()).isEqualTo(Edt.call(() -> frame.editor().document().pattern()));
        // another window starting now does not take it for lost work: this open window holds it
        assertThat(RecoveryFiles.find(dir.resolve("user"), java.util.List.of(), null)).isEmpty();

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
        SCRIPTED.answers.push(ProjectDialogs.Answer.DISCARD);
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
        SCRIPTED.answers.push(ProjectDialogs.Answer.CANCEL);
        SwingUtilities.invokeAndWait(projects::closeWindow);
        assertThat(Edt.call(frame::isDisplayable)).isTrue();
    }

    /** The editor's edge length field (call on the event thread). */
    private static JSpinner edgeField(java.awt.Container c) {
        for (java.awt.Component k : c.getComponents()) {
            if (k instanceof JSpinner s && s.getToolTipText() != null && s.getToolTipText().contains("Mesh edge length")) return s;
            if (k instanceof java.awt.Container inner) {
                JSpinner s = edgeField(inner);
                if (s != null) return s;
            }
        }
        return null;
    }

    private static double edgeCentimetres() {
        return ((Number) edgeField(frame).getValue()).doubleValue();
    }

    private static void awaitTitle(String title) throws Exception {
        for (int i = 0; i < 200 && !Edt.call(frame::getTitle).equals(title); i++) Thread.sleep(100);
        assertThat(Edt.call(frame::getTitle)).isEqualTo(title);
    }

    @Test
    @Order(2)
    void aWrappedGarmentOnABodyFileComesBackAndAMovedBodyIsAskedFor() throws Exception {
        ProjectActions projects = frame.projects();
        Path body = Files.copy(Path.of("models/makehuman-default-apose.obj"), Files.createDirectories(dir.resolve("bodies")).resolve("me.obj"));
        // its bones sidecar: found, not fitted
        Files.copy(Path.of("models/makehuman-default-apose.bones.json"), dir.resolve("bodies/me.bones.json"));
        SCRIPTED.answers.push(ProjectDialogs.Answer.DISCARD);
        assertThat(Edt.call(projects::confirmDiscard)).isTrue();
        Edt.call(() -> frame.openBody(body)).get();
        for (int i = 0; i < 100 && Edt.call(() -> frame.dressing().scene().bodyFile()) == null; i++) Thread.sleep(100);
        SwingUtilities.invokeAndWait(() -> frame.dressing().setStrokes(dev.kitsuke.wrap.StrokeSet.ofBody(DefaultScene.create().bodyStrokes()), null));
        // coarse cloth: a quick wrap
        SwingUtilities.invokeAndWait(() -> frame.editor().meshOverlay().setEdgeLength(0.04, frame.editor().document().pattern()));
        Edt.call(() -> frame.dressing().wrap()).get();
        for (int i = 0; i < 100 && Edt.call(() -> frame.dressing().quality()) == null; i++) Thread.sleep(100);
        assertThat(Edt.call(() -> frame.dressing().quality())).as("a garment").isNotNull();

        Path c = Files.createDirectories(dir.resolve("work")).resolve("c.kitsuke");
        assertThat(Edt.call(() -> projects.saveTo(c))).isTrue();
        float[] saved = ProjectReader.read(c).garment().positions();
        assertThat(ProjectReader.read(c).body().file()).isEqualTo("../bodies/me.obj");

        // the edge length field shows the length in use: set by the field here, then the opened project's
        assertThat(Edt.call(() -> edgeCentimetres())).isCloseTo(4.0, org.assertj.core.data.Offset.offset(1e-9));
        SwingUtilities.invokeAndWait(() -> edgeField(frame).setValue(2.0));
        assertThat(Edt.call(() -> frame.editor().meshOverlay().edgeLength())).isEqualTo(0.02);

        // the body file moves: opening asks where it went, and the project then has unsaved changes
        SCRIPTED.movedBody = Files.move(body, Files.createDirectories(dir.resolve("elsewhere")).resolve("me.obj"));
        try {
            Edt.call(() -> projects.open(c)).get();
        } catch (java.util.concurrent.ExecutionException e) {
            assertThat(e.getCause()).isInstanceOf(dev.kitsuke.project.ProjectBodyLoader.MissingBodyException.class);
        }
        awaitTitle("Kitsuke \u2014 c.kitsuke \u2022");
        assertThat(Edt.call(() -> frame.editor().meshOverlay().edgeLength())).isEqualTo(0.04);
        assertThat(Edt.call(() -> edgeCentimetres())).isCloseTo(4.0, org.assertj.core.data.Offset.offset(1e-9));
        for (int i = 0; i < 100 && Edt.call(() -> frame.dressing().quality()) == null; i++) Thread.sleep(100);
        assertThat(Edt.call(() -> frame.dressing().scene().garment().positions())).containsExactly(saved);
        assertThat(Edt.call(() -> frame.dressing().scene().bodyFile())).isEqualTo(SCRIPTED.movedBody);
        Path d = dir.resolve("work/d.kitsuke");
        assertThat(Edt.call(() -> projects.saveTo(d))).isTrue();
        assertThat(ProjectReader.read(d).body().file()).isEqualTo("../elsewhere/me.obj");
        assertThat(ProjectReader.read(d).garment()).isEqualTo(ProjectReader.read(c).garment());
        assertThat(ProjectReader.read(d).withBody(ProjectReader.read(c).body())).isEqualTo(ProjectReader.read(c));
    }

    @Test
    @Order(3)
    void aRelaxRunIsAnUnsavedChangeThatClosingEndsFirst() throws Exception {
        // d.kitsuke, just saved: clean, with nothing to undo
        awaitTitle("Kitsuke \u2014 d.kitsuke");
        javax.swing.JMenuItem undo = Edt.call(() -> frame.getJMenuBar().getMenu(1).getItem(0));
        assertThat(Edt.call(undo::isEnabled)).isFalse();
        javax.swing.Action relax = Edt.call(() -> frame.dressing().menuActions().stream()
                .filter(a -> a != null && "Relax".equals(a.getValue(javax.swing.Action.NAME))).findFirst().orElseThrow());
        SwingUtilities.invokeAndWait(() -> ((ToggleAction) relax).setOn(true));
        // as soon as the run changes the garment: the dirty mark, and Undo names the run
        awaitTitle("Kitsuke \u2014 d.kitsuke \u2022");
        assertThat(Edt.call(undo::isEnabled)).isTrue();
        assertThat(Edt.call(undo::getText)).isEqualTo("Undo Relax");
        // closing ends the run, which becomes the step, then asks; Cancel keeps the window
        SCRIPTED.answers.push(ProjectDialogs.Answer.CANCEL);
        SwingUtilities.invokeAndWait(frame.projects()::closeWindow);
        assertThat(SCRIPTED.answers).isEmpty();
        assertThat(Edt.call(frame::isDisplayable)).isTrue();
        assertThat(relax.getValue(javax.swing.Action.SELECTED_KEY)).isEqualTo(false);
        assertThat(Edt.call(() -> frame.history().getUndoPresentationName())).isEqualTo("Undo Relax");
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 d.kitsuke \u2022");
        // undoing the run is clean again
        SwingUtilities.invokeAndWait(() -> frame.history().undoStep());
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 d.kitsuke");
        // saved while a run goes on, the file holds the cloth part-way through it: undoing the run is not clean
        SwingUtilities.invokeAndWait(() -> ((ToggleAction) relax).setOn(true));
        awaitTitle("Kitsuke \u2014 d.kitsuke \u2022");
        assertThat(Edt.call(frame.projects()::save)).isTrue();
        SwingUtilities.invokeAndWait(() -> frame.history().undoStep());
        assertThat(relax.getValue(javax.swing.Action.SELECTED_KEY)).isEqualTo(false);
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 d.kitsuke \u2022");
    }

    @Test
    @Order(4)
    void aProjectThatCannotBeSavedIsOneLineNamingTheFileInWords() throws Exception {
        ScriptedDialogs noting = new ScriptedDialogs(ProjectDialogs.Answer.CANCEL, false);
        SwingUtilities.invokeAndWait(() -> frame.projects().useSurroundings(noting, prefs, dir.resolve("user")));
        Path plain = Files.writeString(dir.resolve("plain"), "x");
        Path target = plain.resolve("p.kitsuke");
        assertThat(Edt.call(() -> frame.projects().saveTo(target))).isFalse();
        String line = target + ": cannot write (" + plain + " is not a folder)";
        assertThat(Edt.call(() -> frame.status().message())).isEqualTo(line);
        // the body file, read for its hash, gone: the line names it
        Path body = Edt.call(() -> frame.dressing().scene().bodyFile());
        Files.delete(body);
        Path e = dir.resolve("work/e.kitsuke");
        assertThat(Edt.call(() -> frame.projects().saveTo(e))).isFalse();
        String gone = e + ": cannot save (" + body + ": no such file)";
        assertThat(Edt.call(() -> frame.status().message())).isEqualTo(gone);
        assertThat(noting.errors).containsExactly("Cannot save: " + line, "Cannot save: " + gone);
    }

    @Test
    @Order(5)
    void aRecentProjectThatIsGoneLeavesTheList() throws Exception {
        Path kept = Files.writeString(dir.resolve("kept.kitsuke"), "{}"), gone = dir.resolve("gone.kitsuke");
        for (int i = 0; i < RecentProjects.COUNT; i++) prefs.remove("recent" + i);
        prefs.put("recent0", gone.toString());
        prefs.put("recent1", kept.toString());
        ScriptedDialogs noting = new ScriptedDialogs(ProjectDialogs.Answer.CANCEL, false);
        SwingUtilities.invokeAndWait(() -> frame.projects().useSurroundings(noting, prefs, dir.resolve("user")));
        assertThat(Edt.call(frame.projects()::recentFiles)).containsExactly(gone, kept);
        try {
            Edt.call(() -> frame.projects().open(gone)).get();
        } catch (java.util.concurrent.ExecutionException expected) {
            // the file is not there: reported on the event thread next
        }
        for (int i = 0; i < 100 && Edt.call(noting.errors::isEmpty); i++) Thread.sleep(50);
        assertThat(noting.errors).containsExactly("Cannot open project: " + gone + ": no such file (taken off File > Open Recent)");
        assertThat(Edt.call(frame.projects()::recentFiles)).containsExactly(kept);
        assertThat(prefs.get("recent1", null)).isNull();
    }

    @Test
    @Order(6)
    void aFileNamedOnTheCommandLineOpensByItsKind() throws Exception {
        ScriptedDialogs noting = new ScriptedDialogs(ProjectDialogs.Answer.CANCEL, false);
        SwingUtilities.invokeAndWait(() -> frame.projects().useSurroundings(noting, prefs, dir.resolve("user")));
        // a project (saved by the first test, on the default body)
        Edt.call(() -> frame.projects().openFile(dir.resolve("a.kitsuke")));
        awaitTitle("Kitsuke \u2014 a.kitsuke");
        // one that is not there: the same line and dialog as File > Open
        Path nope = dir.resolve("nope.kitsuke");
        Edt.call(() -> frame.projects().openFile(nope));
        for (int i = 0; i < 100 && Edt.call(noting.errors::isEmpty); i++) Thread.sleep(50);
        assertThat(noting.errors).containsExactly("Cannot open project: " + nope + ": no such file");
        assertThat(Edt.call(frame::getTitle)).isEqualTo("Kitsuke \u2014 a.kitsuke");
        // a sewing pattern is imported
        Path svg = Path.of("../shared/patterns/freesewing-teagan-tshirt.svg");
        Assumptions.assumeTrue(Files.exists(svg), "no shared patterns");
        Edt.call(() -> frame.projects().openFile(svg));
        for (int i = 0; i < 100 && !Edt.call(() -> frame.status().message()).startsWith("Imported"); i++) Thread.sleep(50);
        assertThat(Edt.call(() -> frame.status().message())).startsWith("Imported freesewing-teagan-tshirt.svg: 4 pieces");
        assertThat(Edt.call(() -> frame.editor().document().pattern().pieces())).hasSize(4);
    }

    @Test
    @Order(7)
    void workRecoveredFromACrashedWindowIsHeldSoNoOtherWindowOffersIt() throws Exception {
        ScriptedDialogs taking = new ScriptedDialogs(ProjectDialogs.Answer.DISCARD, true);
        taking.recover = true;
        Path user = dir.resolve("user");
        SwingUtilities.invokeAndWait(() -> frame.projects().useSurroundings(taking, prefs, user));
        // what a window that crashed left: its autosave, under its own process id
        Path lost = RecoveryFiles.untitled(user, 999_999_999L);
        RecoveryFiles.write(new dev.kitsuke.project.Project(dev.kitsuke.project.BodyRef.defaultBody(), DefaultScene.create().pattern(),
                dev.kitsuke.wrap.StrokeSet.EMPTY, null, null, null, dev.kitsuke.project.Settings.defaults()), lost);
        assertThat(RecoveryFiles.find(user, java.util.List.of(), null)).containsExactly(lost.toAbsolutePath());
        assertThat(Edt.call(frame::offerRecovery)).isTrue();
        for (int i = 0; i < 100 && !Edt.call(() -> frame.status().message()).startsWith("Recovered"); i++) Thread.sleep(50);
        assertThat(Edt.call(() -> frame.status().message())).startsWith("Recovered");
        // this window autosaves there from now on, and a window starting now does not offer it (nor delete it)
        assertThat(Edt.call(() -> frame.projects().recoveryFile())).isEqualTo(lost);
        assertThat(dev.kitsuke.project.RecoveryLock.held(lost)).isTrue();
        assertThat(RecoveryFiles.find(user, java.util.List.of(), null)).isEmpty();
    }
}
