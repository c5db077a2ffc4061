package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.io.SvgPatternWriter;
import java.awt.GraphicsEnvironment;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.Future;
import java.util.prefs.Preferences;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** File &gt; Import pattern in the real window: a new project on the body shown, and a bad file changes nothing. */
@Tag("gui")
class PatternImportGuiTest {
    private static MainFrame frame;
    private static Preferences prefs;

    @TempDir
    static Path dir;

    /** Dialogs that go on without saving and note the errors they are shown. */
    private static final ScriptedDialogs SCRIPTED = new ScriptedDialogs(ProjectDialogs.Answer.DISCARD, false);

    @BeforeAll
    static void open() throws Exception {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "no display");
        List<String> warnings = new ArrayList<>();
        DefaultScene scene = DefaultScene.create();
        frame = MainFrame.launch(BodyLoader.loadDefault(warnings), "default character", scene.pattern(), scene.bodyStrokes(), warnings);
        prefs = Preferences.userRoot().node("kitsuke-test-import-" + ProcessHandle.current().pid());
        SwingUtilities.invokeAndWait(() -> frame.projects().useSurroundings(SCRIPTED, prefs, dir.resolve("user")));
    }

    @AfterAll
    static void close() throws Exception {
        GuiFrames.close(frame);
        if (prefs != null) prefs.removeNode();
    }

    private static void await(Future<?> task) throws Exception {
        try {
            task.get();
        } catch (ExecutionException e) {
            // a bad file: the window reports it (asserted below)
        }
        // the worker shows its result on the event thread after the result is in
        for (int i = 0; i < 200 && Edt.call(() -> frame.status().message()).startsWith("Importing"); i++) Thread.sleep(50);
    }

    @Test
    void aPatternFileStartsAnUnsavedProjectOnTheBodyShownAndABadFileChangesNothing() throws Exception {
        Pattern before = Edt.call(() -> frame.editor().document().pattern());
        Path svg = dir.resolve("shirt.svg");
        SvgPatternWriter.write(DefaultScene.create().pattern(), svg);

        await(Edt.call(() -> frame.projects().importPattern(svg)));
        Pattern imported = Edt.call(() -> frame.editor().document().pattern());
        // an SVG written by Kitsuke keeps the seams and strokes, and the status bar says what is left to do
        assertThat(imported.pieces()).hasSameSizeAs(before.pieces());
        assertThat(before.seams()).hasSize(10);
        assertThat(imported.seams()).hasSize(10);
        assertThat(imported.strokes()).hasSize(4);
        assertThat(Edt.call(() -> frame.status().message())).isEqualTo("Imported shirt.svg: 4 pieces, 10 seams: draw the partners of its 4 pattern strokes on the body (K)");
        assertThat(Edt.call(() -> frame.dressing().scene().garment())).isNull();
        assertThat(Edt.call(() -> frame.dressing().scene().strokes().size())).isZero();
        assertThat(Edt.call(frame::getTitle)).endsWith(ProjectActions.DIRTY_MARK);
        assertThat(SCRIPTED.errors).isEmpty();

        // a real FreeSewing pattern
        Path teagan = Path.of("../shared/patterns/freesewing-teagan-tshirt.svg");
        if (Files.isRegularFile(teagan)) {
            await(Edt.call(() -> frame.projects().importPattern(teagan)));
            imported = Edt.call(() -> frame.editor().document().pattern());
            assertThat(imported.seams()).isEmpty();
            assertThat(Edt.call(() -> frame.status().message())).startsWith("Imported freesewing-teagan-tshirt.svg: 4 pieces, no seams: sew them (W)");
            assertThat(SCRIPTED.errors).isEmpty();
            // what is left to do is stale once the pattern is edited (a seam sewn, a piece moved)
            SwingUtilities.invokeAndWait(() -> {
                Pattern p = frame.editor().document().pattern();
                frame.editor().document().apply("Move piece", p.withPiece(0, p.pieces().get(0).withLayout(p.pieces().get(0).tx() + 0.01, 0, 0)));
            });
            assertThat(Edt.call(() -> frame.status().message())).doesNotContain("sew them");
            // a GarmentCode specification brings its stitches as seams
            await(Edt.call(() -> frame.projects().importPattern(teagan.resolveSibling("garmentcode-shirt_specification.json"))));
            imported = Edt.call(() -> frame.editor().document().pattern());
            assertThat(imported.seams()).isNotEmpty();
            assertThat(Edt.call(() -> frame.status().message())).isEqualTo("Imported garmentcode-shirt_specification.json: " + imported.pieces().size()
                    + " pieces, " + imported.seams().size() + " seams: draw strokes (K) on the pattern and the body");
            assertThat(SCRIPTED.errors).isEmpty();
        }

        // a project's pattern brings its seams and pattern strokes; the body shown stays
        String body = Edt.call(() -> frame.status().infoText());
        int bodyVertices = Edt.call(() -> frame.dressing().scene().body().mesh().vertexCount());
        Path project = dir.resolve("shirt" + dev.kitsuke.project.Project.EXTENSION);
        dev.kitsuke.project.ProjectWriter.write(new dev.kitsuke.project.Project(dev.kitsuke.project.BodyRef.defaultBody(), before,
                dev.kitsuke.wrap.StrokeSet.EMPTY, null, null, null, dev.kitsuke.project.Settings.defaults()), project);
        await(Edt.call(() -> frame.projects().importPattern(project)));
        imported = Edt.call(() -> frame.editor().document().pattern());
        assertThat(imported.seams()).isEqualTo(before.seams());
        assertThat(imported.strokes()).hasSameSizeAs(before.strokes()).isNotEmpty();
        assertThat(Edt.call(() -> frame.status().message()))
                .isEqualTo("Imported shirt.kitsuke: 4 pieces, 10 seams: draw the partners of its 4 pattern strokes on the body (K)");
        assertThat(Edt.call(() -> frame.status().infoText())).isEqualTo(body);
        assertThat(Edt.call(() -> frame.dressing().scene().body().mesh().vertexCount())).isEqualTo(bodyVertices);
        assertThat(SCRIPTED.errors).isEmpty();

        Path bad = dir.resolve("bad.svg");
        Files.writeString(bad, "this is not SVG", StandardCharsets.UTF_8);
        await(Edt.call(() -> frame.projects().importPattern(bad)));
        assertThat(SCRIPTED.errors).singleElement().asString().startsWith("Cannot import pattern: ").contains("bad.svg");
        assertThat(Edt.call(() -> frame.status().message())).contains("bad.svg");
        Pattern kept = imported;
        assertThat(Edt.call(() -> frame.editor().document().pattern())).isEqualTo(kept);
        assertThat(Edt.call(frame::getTitle)).endsWith(ProjectActions.DIRTY_MARK);
    }
}
