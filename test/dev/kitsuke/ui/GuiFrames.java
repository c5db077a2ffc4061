package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.pattern.DefaultScene;
import java.awt.Component;
import java.awt.Container;
import java.awt.GraphicsEnvironment;
import java.util.ArrayList;
import java.util.List;
import javax.swing.AbstractButton;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.Assumptions;

/** The window the GUI tests drive: opened on the default scene, searched for buttons, wrapped, closed. */
public final class GuiFrames {
    private GuiFrames() {
    }

    /**
     * Opens the window on the default scene; skips the test when there is no display or no GL.
     *
     * @return the window, shown
     * @throws Exception when building it fails
     */
    public static MainFrame openDefaultScene() throws Exception {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "no display");
        List<String> warnings = new ArrayList<>();
        DefaultScene scene = DefaultScene.create();
        MainFrame frame = MainFrame.launch(BodyLoader.loadDefault(warnings), "default character", scene.pattern(), scene.bodyStrokes(), warnings);
        Assumptions.assumeTrue(frame.view3d().unavailableReason() == null, () -> "no GL: " + frame.view3d().unavailableReason());
        return frame;
    }

    /**
     * @param c    where to look (call on the event thread)
     * @param text the button's text
     * @return the showing button with that text inside c, or null
     */
    public static AbstractButton button(Container c, String text) {
        for (Component k : c.getComponents()) {
            if (k instanceof AbstractButton b && text.equals(b.getText()) && b.isShowing()) return b;
            if (k instanceof Container inner) {
                AbstractButton b = button(inner, text);
                if (b != null) return b;
            }
        }
        return null;
    }

    /**
     * Waits (up to 3 minutes) for a wrap in progress to end, and checks it left a garment.
     *
     * @param frame the window
     * @throws Exception when interrupted or the event thread fails
     */
    public static void awaitGarment(MainFrame frame) throws Exception {
        for (int i = 0; i < 1800 && Edt.call(() -> frame.dressing().wrapping()); i++) Thread.sleep(100);
        assertThat(Edt.call(() -> frame.dressing().garment())).as("a garment after Wrap").isNotNull();
    }

    /**
     * @param frame the window to close, or null
     * @throws Exception when the event thread fails
     */
    public static void close(MainFrame frame) throws Exception {
        if (frame != null) SwingUtilities.invokeAndWait(frame::dispose);
    }
}
