package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.awt.Component;
import java.awt.GraphicsEnvironment;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.swing.JMenu;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** One history for the window: edits of both panes undone and redone from either pane's keys and the Edit menu (needs a display). */
@Tag("gui")
class UndoGuiTest {
    private static MainFrame frame;

    @BeforeAll
    static void open() throws Exception {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "no display");
        java.util.List<String> warnings = new java.util.ArrayList<>();
        DefaultScene scene = DefaultScene.create();
        frame = MainFrame.launch(BodyLoader.loadDefault(warnings), "default character", scene.pattern(), scene.bodyStrokes(), warnings);
    }

    @AfterAll
    static void close() throws Exception {
        GuiFrames.close(frame);
    }

    /** Presses a key with Ctrl (and Shift) on a component, as the keyboard would while it has the focus. */
    private static void press(Component c, int key, boolean shift) throws Exception {
        int mods = InputEvent.CTRL_DOWN_MASK | (shift ? InputEvent.SHIFT_DOWN_MASK : 0);
        SwingUtilities.invokeAndWait(() -> c.dispatchEvent(new KeyEvent(c, KeyEvent.KEY_PRESSED, System.currentTimeMillis(), mods, key, KeyEvent.CHAR_UNDEFINED)));
    }

    private static String editMenuFirst() throws Exception {
        return Edt.call(() -> {
            for (int i = 0; i < frame.getJMenuBar().getMenuCount(); i++) {
                JMenu m = frame.getJMenuBar().getMenu(i);
                if (m.getText().equals("Edit")) return m.getItem(0).getText() + " | " + m.getItem(1).getText();
            }
            return null;
        });
    }

    @Test
    void editsOfBothPanesAreOneHistoryUndoneFromEitherPane() throws Exception {
        Pattern p0 = Edt.call(() -> frame.editor().document().pattern());
        StrokeSet s0 = Edt.call(() -> frame.dressing().strokes());
        SwingUtilities.invokeAndWait(() -> {
            frame.editor().commands().get("Select all").actionPerformed(null);
            frame.editor().commands().get("Flip").actionPerformed(null);
        });
        Pattern p1 = Edt.call(() -> frame.editor().document().pattern());
        assertThat(p1).isNotEqualTo(p0);
        SwingUtilities.invokeAndWait(() -> frame.dressing().setStrokes(s0.withRemoved(0), null));
        StrokeSet s1 = Edt.call(() -> frame.dressing().strokes());
        assertThat(editMenuFirst()).isEqualTo("Undo Edit strokes | Redo");

        Component view = frame.view3d(), canvas = frame.editor().canvas();
        press(view, KeyEvent.VK_Z, false);
        assertThat(Edt.call(() -> frame.dressing().strokes())).isEqualTo(s0);
        assertThat(editMenuFirst()).isEqualTo("Undo Flip | Redo Edit strokes");
        press(view, KeyEvent.VK_Z, false);
        assertThat(Edt.call(() -> frame.editor().document().pattern())).isEqualTo(p0);
        press(canvas, KeyEvent.VK_Y, false);
        assertThat(Edt.call(() -> frame.editor().document().pattern())).isEqualTo(p1);
        press(view, KeyEvent.VK_Y, false);
        assertThat(Edt.call(() -> frame.dressing().strokes())).isEqualTo(s1);
        press(canvas, KeyEvent.VK_Z, false);
        press(canvas, KeyEvent.VK_Z, false);
        assertThat(Edt.call(() -> frame.editor().document().pattern())).isEqualTo(p0);
        press(view, KeyEvent.VK_Z, true);
        assertThat(Edt.call(() -> frame.editor().document().pattern())).isEqualTo(p1);
        press(canvas, KeyEvent.VK_Z, true);
        assertThat(Edt.call(() -> frame.dressing().strokes())).isEqualTo(s1);
        assertThat(Edt.call(() -> frame.status().message())).isEqualTo("Redo Edit strokes");
    }

    @Test
    void openingAnotherBodyIsUndoneToTheBodyAndStrokesBefore() throws Exception {
        Path obj = Path.of(DefaultScene.BODY);
        Assumptions.assumeTrue(Files.isRegularFile(obj), "no " + obj);
        Body before = Edt.call(frame::body);
        StrokeSet strokes = Edt.call(() -> frame.dressing().strokes());
        Body opened = Edt.call(() -> frame.openBody(obj)).get();
        // the worker's done() runs on the event thread after get() returns
        for (int i = 0; i < 100 && Edt.call(frame::body) != opened; i++) Thread.sleep(50);
        assertThat(Edt.call(frame::body)).isSameAs(opened);
        // the body strokes come along onto the new body, numbers kept
        StrokeSet carried = Edt.call(() -> frame.dressing().strokes());
        assertThat(carried.sorted(Surface.BODY).stream().map(s -> s.order()).toList())
                .isEqualTo(strokes.sorted(Surface.BODY).stream().map(s -> s.order()).toList()).isNotEmpty();
        String name = "Open body " + obj.getFileName();
        assertThat(Edt.call(frame.history()::undoStep)).isEqualTo("Undo " + name);
        assertThat(Edt.call(frame::body)).isSameAs(before);
        assertThat(Edt.call(() -> frame.dressing().strokes())).isEqualTo(strokes);
        assertThat(Edt.call(frame.history()::redoStep)).isEqualTo("Redo " + name);
        assertThat(Edt.call(frame::body)).isSameAs(opened);
        assertThat(Edt.call(() -> frame.dressing().strokes())).isEqualTo(carried);
    }
}
