package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.render.Palette;
import java.awt.GraphicsEnvironment;
import java.awt.Window;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.swing.JDialog;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Opens the real window (needs a display: run under xvfb-run with -Pgui). */
@Tag("gui")
class MainFrameGuiTest {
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

    @Test
    void bothPanesShowAndTheLeftOneShowsTheBody() throws Exception {
        assertThat(Edt.call(() -> frame.split().getLeftComponent())).isSameAs(frame.dressing());
        assertThat(Edt.call(() -> frame.split().getRightComponent())).isSameAs(frame.editor());
        assertThat(Edt.call(() -> frame.view3d().isShowing() && frame.editor().isShowing())).isTrue();
        assertThat(Edt.call(() -> frame.view3d().getWidth() > 200 && frame.editor().getWidth() > 200)).isTrue();
        Assumptions.assumeTrue(frame.view3d().unavailableReason() == null, () -> "no GL: " + frame.view3d().unavailableReason());

        BufferedImage view = null;
        for (int i = 0; i < 200 && view == null; i++) {
            Thread.sleep(100);
            view = Edt.call(() -> frame.view3d().snapshot());
        }
        assertThat(view).as("a 3D frame within 20 s").isNotNull();
        int body = 0;
        for (int y = 0; y < view.getHeight(); y++) {
            for (int x = 0; x < view.getWidth(); x++) if ((view.getRGB(x, y) & 0xFFFFFF) != Palette.BACKGROUND_3D) body++;
        }
        assertThat(body).as("body pixels").isGreaterThan(view.getWidth() * view.getHeight() / 20);

        BufferedImage window = Edt.call(() -> {
            BufferedImage img = new BufferedImage(frame.getRootPane().getWidth(), frame.getRootPane().getHeight(), BufferedImage.TYPE_INT_RGB);
            frame.getRootPane().paint(img.getGraphics());
            return img;
        });
        Files.createDirectories(Path.of("target"));
        ImageIO.write(window, "png", Path.of("target/gui-smoke.png").toFile());
        assertThat(Files.size(Path.of("target/gui-smoke.png"))).isGreaterThan(10_000);
    }

    @Test
    void bonesFittedToTheDefaultBodyShowAndHide() throws Exception {
        Assumptions.assumeTrue(frame.view3d().unavailableReason() == null, "no GL");
        SwingUtilities.invokeAndWait(() -> frame.setBonesShown(true));
        String message = "";
        for (int i = 0; i < 200 && !message.endsWith(" bones"); i++) {
            Thread.sleep(100);
            message = Edt.call(() -> frame.status().message());
        }
        assertThat(message).isEqualTo("10 bones");
        int yellow = 0;
        for (int i = 0; i < 100 && yellow < 500; i++) {
            Thread.sleep(100);
            BufferedImage view = Edt.call(() -> frame.view3d().snapshot());
            yellow = 0;
            for (int y = 0; y < view.getHeight(); y++) {
                for (int x = 0; x < view.getWidth(); x++) {
                    int c = view.getRGB(x, y);
                    if (((c >> 16) & 0xFF) > (c & 0xFF) + 70 && ((c >> 8) & 0xFF) > (c & 0xFF) + 50) yellow++;
                }
            }
        }
        assertThat(yellow).as("bone pixels").isGreaterThanOrEqualTo(500);
        ImageIO.write(Edt.call(() -> frame.view3d().snapshot()), "png", Path.of("target/gui-bones.png").toFile());
        SwingUtilities.invokeAndWait(() -> frame.setBonesShown(false));
    }

    @Test
    void theViewSavesAsShownAndAnUnwritablePlaceIsOneLine(@TempDir Path dir) throws Exception {
        Assumptions.assumeTrue(frame.view3d().unavailableReason() == null, "no GL");
        for (int i = 0; i < 200 && Edt.call(() -> frame.view3d().snapshot()) == null; i++) Thread.sleep(100);
        Path png = dir.resolve("view.png");
        assertThat(Edt.call(() -> frame.saveViewPng(png))).isTrue();
        BufferedImage img = ImageIO.read(png.toFile());
        assertThat(img.getWidth()).isEqualTo(Edt.call(() -> frame.view3d().getWidth()));
        int body = 0;
        for (int y = 0; y < img.getHeight(); y++) for (int x = 0; x < img.getWidth(); x++) if ((img.getRGB(x, y) & 0xFFFFFF) != Palette.BACKGROUND_3D) body++;
        assertThat(body).isGreaterThan(img.getWidth() * img.getHeight() / 20);
        Path blocked = dir.resolve("not-a-dir");
        Files.writeString(blocked, "x");
        assertThat(Edt.call(() -> frame.saveViewPng(blocked.resolve("view.png")))).isFalse();
        assertThat(Edt.call(() -> frame.status().message())).isEqualTo(blocked.resolve("view.png") + ": cannot write (" + blocked + " is not a folder)");
    }

    @Test
    void aBadBodyFileIsReportedInOneLineAndChangesNothing(@TempDir Path dir) throws Exception {
        Path bad = dir.resolve("broken.obj");
        Files.writeString(bad, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
        String infoBefore = Edt.call(() -> frame.status().infoText());
        var worker = Edt.call(() -> frame.openBody(bad));
        String expected = bad + ":4: vertex index 7 out of range (3 defined so far)";
        String message = null;
        for (int i = 0; i < 100; i++) {
            Thread.sleep(100);
            message = Edt.call(() -> frame.status().message());
            if (message.equals(expected)) break;
        }
        assertThat(worker.isDone()).isTrue();
        assertThat(message).isEqualTo(expected).doesNotContain("\n").doesNotContain("Exception");
        // the error dialog says the same line; close it
        JDialog dialog = null;
        for (int i = 0; i < 50 && dialog == null; i++) {
            dialog = Edt.call(() -> {
                for (Window w : Window.getWindows()) if (w instanceof JDialog d && d.isShowing()) return d;
                return null;
            });
            if (dialog == null) Thread.sleep(100);
        }
        assertThat(dialog).isNotNull();
        JDialog shown = dialog;
        SwingUtilities.invokeLater(shown::dispose);
        assertThat(Edt.call(() -> frame.status().infoText())).isEqualTo(infoBefore);
    }

    @Test
    void aLongMessageOrAProgressBarDoesNotResizeThe3DView() throws Exception {
        java.awt.Dimension before = Edt.call(() -> {
            frame.status().show("Saved");
            frame.validate();
            return frame.view3d().getSize();
        });
        java.awt.Dimension after = Edt.call(() -> {
            frame.status().warning("Wrapped in 3.3 s \u2014 quality bars not met: 130 edges through the body, 530 flipped, strain max 901 %;"
                    + " strain up to 254 % with 6 pieces reached only through seams, without a stroke");
            frame.status().startProgress("Wrapping", () -> { });
            frame.validate();
            return frame.view3d().getSize();
        });
        SwingUtilities.invokeAndWait(() -> {
            frame.status().endProgress();
            frame.status().show(" ");
        });
        assertThat(after).isEqualTo(before);
    }

    @Test
    void anErrorOrWarningGoesOnceSomethingIsEditedAndAPlainMessageStays() throws Exception {
        int[] state = {0};
        for (String alarm : new String[] {"error", "warning"}) {
            Edt.call(() -> {
                if (alarm.equals("error")) frame.status().error("Cannot wrap: strokes: none drawn");
                else frame.status().warning("Wrapped in 3.3 s \u2014 quality bars not met: 130 edges through the body");
                return frame.history().addEdit(new dev.kitsuke.ui.undo.StateEdit<>("Sew", 0, 1, v -> state[0] = v));
            });
            assertThat(Edt.call(() -> frame.status().message().isBlank() && !frame.status().alarmed())).as(alarm).isTrue();
        }
        Edt.call(() -> {
            frame.status().show("Sewn");
            return frame.history().addEdit(new dev.kitsuke.ui.undo.StateEdit<>("Sew", 1, 2, v -> state[0] = v));
        });
        assertThat(Edt.call(() -> frame.status().message())).isEqualTo("Sewn");
    }

    @Test
    void theFocusComesBackToTheComponentThatHadItWhenADialogCloses() throws Exception {
        // under Xvfb without a window manager nothing else gives it back (the key shortcuts did nothing)
        Edt.call(() -> {
            frame.toFront();
            frame.editor().canvas().requestFocus();
            return null;
        });
        for (int i = 0; i < 50 && !Edt.call(() -> frame.editor().canvas().isFocusOwner()); i++) Thread.sleep(100);
        Assumptions.assumeTrue(Edt.call(() -> frame.editor().canvas().isFocusOwner()), "the window does not take the focus here");
        SwingUtilities.invokeLater(() -> javax.swing.JOptionPane.showMessageDialog(frame, "a message", "Test", javax.swing.JOptionPane.INFORMATION_MESSAGE));
        JDialog dialog = null;
        for (int i = 0; i < 100 && dialog == null; i++) {
            Thread.sleep(50);
            dialog = Edt.call(() -> {
                for (Window w : frame.getOwnedWindows()) if (w instanceof JDialog d && d.isShowing()) return d;
                return null;
            });
        }
        assertThat(dialog).as("the message dialog").isNotNull();
        JDialog shown = dialog;
        for (int i = 0; i < 50 && !Edt.call(shown::isFocused); i++) Thread.sleep(100);
        assertThat(Edt.call(() -> shown.isFocused() && !frame.isFocused())).as("the dialog takes the focus").isTrue();
        SwingUtilities.invokeAndWait(shown::dispose);
        for (int i = 0; i < 50 && !Edt.call(() -> frame.editor().canvas().isFocusOwner()); i++) Thread.sleep(100);
        assertThat(Edt.call(() -> frame.isFocused() && frame.editor().canvas().isFocusOwner())).isTrue();
    }
}
