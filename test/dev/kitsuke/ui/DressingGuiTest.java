package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.awt.Window;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import javax.swing.JComponent;
import javax.swing.JDialog;
import javax.swing.SwingUtilities;
import org.joml.Vector3f;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;

/** Dressing in the real window: Wrap on the default scene, the view toggles, strokes drawn with the mouse (needs a display). */
@Tag("gui")
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class DressingGuiTest {
    private static MainFrame frame;

    @BeforeAll
    static void open() throws Exception {
        frame = GuiFrames.openDefaultScene();
    }

    @AfterAll
    static void close() throws Exception {
        GuiFrames.close(frame);
    }

    private static void click(String text) throws Exception {
        AbstractButton b = Edt.call(() -> GuiFrames.button(frame.dressing(), text));
        assertThat(b).as("button " + text).isNotNull();
        SwingUtilities.invokeAndWait(b::doClick);
    }

    /** @return whether the left pane's toggle button with that text is pressed (event thread) */
    private static boolean pressed(String text) {
        return GuiFrames.button(frame.dressing(), text).isSelected();
    }

    private static void awaitWrap() throws Exception {
        for (int i = 0; i < 1800 && Edt.call(() -> frame.dressing().wrapping()); i++) Thread.sleep(100);
        assertThat(Edt.call(() -> frame.dressing().wrapping())).as("wrap finished within 3 minutes").isFalse();
    }

    private static void save(JComponent c, String name) throws Exception {
        Thread.sleep(1500);
        BufferedImage img = Edt.call(() -> {
            BufferedImage i = new BufferedImage(c.getWidth(), c.getHeight(), BufferedImage.TYPE_INT_RGB);
            c.paint(i.getGraphics());
            return i;
        });
        Files.createDirectories(Path.of("target"));
        ImageIO.write(img, "png", Path.of("target", name).toFile());
        assertThat(Files.size(Path.of("target", name))).isGreaterThan(10_000);
    }

    @Test
    @Order(1)
    void pressingWrapOnTheDefaultSceneDressesTheBodyAndShowsTheFigures() throws Exception {
        assertThat(Edt.call(() -> frame.dressing().quality())).isNull();
        click("Wrap");
        assertThat(Edt.call(() -> frame.status().busy())).as("progress bar while wrapping").isTrue();
        // the growth is watched: part of the garment shows before the wrap is done
        Thread.sleep(4000);
        if (Edt.call(() -> frame.dressing().wrapping())) save(frame.dressing(), "gui-wrap-growing.png");
        awaitWrap();
        ClothQuality q = Edt.call(() -> frame.dressing().quality());
        assertThat(q).as("a garment after Wrap").isNotNull();
        assertThat(q.nanVertices()).isZero();
        assertThat(q.triangles()).isGreaterThan(1000);
        assertThat(Edt.call(() -> frame.status().busy())).isFalse();
        String figures = Edt.call(() -> frame.status().garmentText());
        assertThat(figures).contains("NaN 0").contains("inside " + q.penetratingVertices()).contains("strain max").contains("wrap ");
        assertThat(Edt.call(() -> frame.status().message())).startsWith("Wrapped in ");
        // the figures and the message warn exactly when a quality bar is missed
        assertThat(Edt.call(() -> frame.status().garmentGood())).isEqualTo(q.meetsBars());
        assertThat(Edt.call(() -> frame.status().alarmed())).isEqualTo(!q.meetsBars());

        save(frame.getRootPane(), "gui-wrap.png");
        for (ViewPreset side : new ViewPreset[] {ViewPreset.BACK, ViewPreset.SIDE}) {
            SwingUtilities.invokeAndWait(() -> frame.view3d().setView(side));
            save(frame.dressing(), "gui-wrap-" + side.name().toLowerCase() + ".png");
        }
        SwingUtilities.invokeAndWait(() -> frame.view3d().setView(ViewPreset.FRONT));
    }

    @Test
    @Order(2)
    void strainMapAndWireframeToggleOnAndOff() throws Exception {
        click("Strain");
        click("Wireframe");
        assertThat(Edt.call(() -> GuiFrames.button(frame.dressing(), "Strain").isSelected())).isTrue();
        save(frame.dressing(), "gui-wrap-strain.png");
        assertThat(Edt.call(() -> frame.dressing().strainLegendShown())).isTrue();
        // without a garment there is nothing the legend's colours stand for
        Edt.call(() -> frame.history().undoStep());
        assertThat(Edt.call(() -> frame.dressing().garment() == null && !frame.dressing().strainLegendShown())).isTrue();
        Edt.call(() -> frame.history().redoStep());
        assertThat(Edt.call(() -> frame.dressing().garment() != null && frame.dressing().strainLegendShown())).isTrue();
        click("Strain");
        assertThat(Edt.call(() -> frame.dressing().strainLegendShown())).isFalse();
        click("Wireframe");
        assertThat(Edt.call(() -> GuiFrames.button(frame.dressing(), "Wireframe").isSelected())).isFalse();
    }

    @Test
    @Order(3)
    void relaxRunsAndStopsAndTheFiguresStayFinite() throws Exception {
        click("Relax");
        Thread.sleep(2500);
        click("Relax");
        Thread.sleep(500);
        ClothQuality q = Edt.call(() -> frame.dressing().quality());
        assertThat(q.nanVertices()).isZero();
        assertThat(Edt.call(() -> frame.status().garmentText())).contains("NaN 0");
    }

    @Test
    @Order(4)
    void cancellingAWrapKeepsTheGarmentAsItWas() throws Exception {
        ClothQuality before = Edt.call(() -> frame.dressing().quality());
        click("Wrap");
        SwingUtilities.invokeAndWait(() -> frame.dressing().cancelWrap());
        awaitWrap();
        assertThat(Edt.call(() -> frame.dressing().quality())).isSameAs(before);
        assertThat(Edt.call(() -> frame.status().message())).startsWith("Wrap cancelled");
    }

    @Test
    @Order(5)
    void strokesDrawnWithTheMouseAreNumberedAndTheLaserDrawsTwo() throws Exception {
        SwingUtilities.invokeAndWait(() -> frame.dressing().setStrokes(frame.dressing().strokes().without(Surface.CLOTH), null));
        int before = Edt.call(() -> frame.dressing().strokes().count(Surface.BODY));
        click("Draw");
        // drag down the right thigh, below the shirt, seen from the front
        drag(new Vector3f(-0.1f, 0.85f, 0.1f), new Vector3f(-0.1f, 0.72f, 0.1f), 0);
        assertThat(Edt.call(() -> frame.dressing().strokes().count(Surface.BODY))).isEqualTo(before + 1);
        assertThat(Edt.call(() -> frame.dressing().strokes().sorted(Surface.BODY).get(before).order())).isEqualTo(before + 1);
        click("Laser");
        // one choice: Laser pressed releases Draw, and the tool draws two strokes a drag
        assertThat(Edt.call(() -> pressed("Draw") + " " + pressed("Laser"))).isEqualTo("false true");
        drag(new Vector3f(0.1f, 0.85f, 0.1f), new Vector3f(0.1f, 0.72f, 0.1f), 0);
        assertThat(Edt.call(() -> frame.dressing().strokes().count(Surface.BODY))).isEqualTo(before + 3);
        save(frame.dressing(), "gui-strokes.png");
        click("Draw");
        assertThat(Edt.call(() -> pressed("Draw") + " " + pressed("Laser"))).isEqualTo("true false");

        // click the first new stroke to select it, delete it: the others keep their numbers until renumbered
        drag(new Vector3f(-0.1f, 0.8f, 0.1f), new Vector3f(-0.1f, 0.8f, 0.1f), 0);
        assertThat(Edt.call(() -> frame.status().message())).startsWith("Body stroke " + (before + 1) + " selected");
        click("Delete");
        assertThat(Edt.call(() -> frame.dressing().strokes().sorted(Surface.BODY).stream().map(s -> s.order()).toList()))
                .endsWith(before + 2, before + 3);
        click("Renumber");
        assertThat(Edt.call(() -> frame.dressing().strokes().sorted(Surface.BODY).stream().map(s -> s.order()).toList()))
                .endsWith(before + 1, before + 2);
        assertThat(Edt.call(() -> frame.status().message())).isEqualTo("Strokes renumbered: body " + (before + 2) + " \u2192 " + (before + 1)
                + ", body " + (before + 3) + " \u2192 " + (before + 2) + " (each pairs with the stroke of its new number)");

        // a drag that starts on the shirt draws on the cloth
        drag(new Vector3f(0.03f, 1.2f, 0.14f), new Vector3f(0.03f, 1.05f, 0.14f), 0);
        assertThat(Edt.call(() -> frame.dressing().strokes().count(Surface.CLOTH))).isEqualTo(1);
        save(frame.dressing(), "gui-cloth-stroke.png");
        assertThat(Edt.call(() -> GuiFrames.button(frame.dressing(), "Wrap again"))).isNotNull();
        click("Draw");

        // wrap again with strokes that do not pair: refused with one line, nothing changes
        ClothQuality q = Edt.call(() -> frame.dressing().quality());
        // refused before any work starts: its dialog is modal, so the click returns once it is closed
        AbstractButton again = Edt.call(() -> GuiFrames.button(frame.dressing(), "Wrap again"));
        SwingUtilities.invokeLater(again::doClick);
        closeDialog();
        awaitWrap();
        String message = Edt.call(() -> frame.status().message());
        assertThat(message).startsWith("Cannot wrap: ").contains("1 stroke on the cloth (1), " + (before + 2) + " on the body")
                .contains(" have no partner on the cloth")
                .doesNotContain("\n").doesNotContain("Exception");
        assertThat(Edt.call(() -> frame.dressing().quality())).isSameAs(q);
    }

    /** Drags in the 3D view between the screen images of two world points. */
    private static void drag(Vector3f from, Vector3f to, int modifiers) throws Exception {
        JComponent view = frame.view3d();
        Vector3f a = new Vector3f(), b = new Vector3f();
        Edt.call(() -> {
            frame.view3d().camera().update(view.getWidth(), view.getHeight());
            frame.view3d().camera().project(from.x, from.y, from.z, a);
            frame.view3d().camera().project(to.x, to.y, to.z, b);
            return null;
        });
        int mods = InputEvent.BUTTON1_DOWN_MASK | modifiers;
        SwingUtilities.invokeAndWait(() -> {
            long t = System.currentTimeMillis();
            view.dispatchEvent(new MouseEvent(view, MouseEvent.MOUSE_PRESSED, t, mods, (int) a.x, (int) a.y, 1, false, MouseEvent.BUTTON1));
            for (int i = 1; i <= 20; i++) {
                int x = Math.round(a.x + (b.x - a.x) * i / 20), y = Math.round(a.y + (b.y - a.y) * i / 20);
                view.dispatchEvent(new MouseEvent(view, MouseEvent.MOUSE_DRAGGED, t + i, mods, x, y, 0, false, MouseEvent.BUTTON1));
            }
            view.dispatchEvent(new MouseEvent(view, MouseEvent.MOUSE_RELEASED, t + 21, modifiers, (int) b.x, (int) b.y, 1, false, MouseEvent.BUTTON1));
        });
    }

    private static void closeDialog() throws Exception {
        JDialog dialog = null;
        for (int i = 0; i < 50 && dialog == null; i++) {
            dialog = Edt.call(() -> {
                for (Window w : Window.getWindows()) if (w instanceof JDialog d && d.isShowing()) return d;
                return null;
            });
            if (dialog == null) Thread.sleep(100);
        }
        assertThat(dialog).as("the refusal's dialog").isNotNull();
        JDialog shown = dialog;
        SwingUtilities.invokeLater(shown::dispose);
    }
}
