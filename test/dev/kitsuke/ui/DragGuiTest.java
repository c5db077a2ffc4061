package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.drag.Pins;
import dev.kitsuke.ui.view3d.DragTool3D;
import dev.kitsuke.ui.view3d.PinTool3D;
import java.awt.event.InputEvent;
import java.awt.event.MouseEvent;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import org.joml.Vector3f;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/** Dragging and pinning the wrapped default T-shirt with the mouse in the real window (needs a display). */
@Tag("gui")
class DragGuiTest {
    private static MainFrame frame;

    @BeforeAll
    static void openAndWrap() throws Exception {
        frame = GuiFrames.openDefaultScene();
        click("Wrap");
        GuiFrames.awaitGarment(frame);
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

    private static Vector3f screen(Vector3f world) throws Exception {
        JComponent view = frame.view3d();
        return Edt.call(() -> frame.view3d().camera().update(view.getWidth(), view.getHeight()).project(world.x, world.y, world.z, new Vector3f()));
    }

    private static void mouse(int id, Vector3f at, int mods) throws Exception {
        JComponent view = frame.view3d();
        SwingUtilities.invokeAndWait(() -> view.dispatchEvent(new MouseEvent(view, id, System.currentTimeMillis(), mods,
                Math.round(at.x), Math.round(at.y), id == MouseEvent.MOUSE_DRAGGED ? 0 : 1, false, MouseEvent.BUTTON1)));
    }

    /** Drags with the left button between the screen images of two world points, in 20 moves a few ms apart. */
    private static void drag(Vector3f from, Vector3f to) throws Exception {
        Vector3f a = screen(from), b = screen(to);
        mouse(MouseEvent.MOUSE_PRESSED, a, InputEvent.BUTTON1_DOWN_MASK);
        for (int i = 1; i <= 20; i++) {
            mouse(MouseEvent.MOUSE_DRAGGED, new Vector3f(a).lerp(b, i / 20f), InputEvent.BUTTON1_DOWN_MASK);
            Thread.sleep(10);
        }
        mouse(MouseEvent.MOUSE_RELEASED, b, 0);
    }

    private static void awaitDrag() throws Exception {
        for (int i = 0; i < 600 && Edt.call(() -> frame.dressing().dragControls().dragging()); i++) Thread.sleep(50);
        assertThat(Edt.call(() -> frame.dressing().dragControls().dragging())).as("the drag settled").isFalse();
    }

    @Test
    void aPinClickHoldsAndADragMovesTheClothAsOneUndoStep() throws Exception {
        assertThat(Edt.call(() -> frame.view3d().tool())).as("Drag is the tool once there is a garment").isInstanceOf(DragTool3D.class);
        Garment g = Edt.call(() -> frame.dressing().garment());

        // Pin: a click on the front of the shirt pins one cloth point, drawn in the view
        click("Pin");
        assertThat(Edt.call(() -> frame.view3d().tool())).isInstanceOf(PinTool3D.class);
        Vector3f pinAt = screen(new Vector3f(0.09f, 1.0f, 0.14f));
        mouse(MouseEvent.MOUSE_PRESSED, pinAt, InputEvent.BUTTON1_DOWN_MASK);
        mouse(MouseEvent.MOUSE_RELEASED, pinAt, 0);
        boolean[] pinned = g.pins();
        assertThat(Pins.count(pinned)).isEqualTo(1);
        assertThat(Edt.call(() -> frame.dressing().dragControls().pinsShown())).isEqualTo(1);
        int pin = 0;
        while (!pinned[pin]) pin++;

        // Drag: grabbed at the centre front, 8 cm down
        click("Drag");
        assertThat(Edt.call(() -> frame.view3d().tool())).isInstanceOf(DragTool3D.class);
        float[] before = g.positions();
        // a click on the cloth is no drag: nothing moves and no undo step is made (checked at the end)
        Vector3f clickAt = screen(new Vector3f(-0.05f, 1.1f, 0.14f));
        mouse(MouseEvent.MOUSE_PRESSED, clickAt, InputEvent.BUTTON1_DOWN_MASK);
        mouse(MouseEvent.MOUSE_RELEASED, clickAt, 0);
        awaitDrag();
        assertThat(g.positions()).containsExactly(before);
        drag(new Vector3f(0f, 1.15f, 0.14f), new Vector3f(0f, 1.07f, 0.14f));
        awaitDrag();
        float[] after = g.positions();
        double max = 0;
        for (int v = 0; v < after.length / 3; v++) {
            assertThat(Float.isFinite(after[3 * v]) && Float.isFinite(after[3 * v + 1]) && Float.isFinite(after[3 * v + 2])).isTrue();
            double dx = after[3 * v] - before[3 * v], dy = after[3 * v + 1] - before[3 * v + 1], dz = after[3 * v + 2] - before[3 * v + 2];
            max = Math.max(max, Math.sqrt(dx * dx + dy * dy + dz * dz));
        }
        assertThat(max).as("the grabbed point followed the cursor 8 cm down").isGreaterThan(0.05);
        assertThat(new float[] {after[3 * pin], after[3 * pin + 1], after[3 * pin + 2]})
                .as("the pin held").containsExactly(before[3 * pin], before[3 * pin + 1], before[3 * pin + 2]);
        assertThat(Edt.call(() -> frame.status().garmentText())).contains("NaN 0");
        save("gui-drag.png");

        // the drag is one step of Edit > Undo, and the pin click the one before it
        assertThat(Edt.call(() -> frame.dressing().history().undoStep())).contains("Drag cloth");
        assertThat(g.positions()).containsExactly(before);
        assertThat(Edt.call(() -> frame.dressing().history().undoStep())).contains("Pin");
        assertThat(Pins.count(g.pins())).isZero();
        assertThat(Edt.call(() -> frame.dressing().dragControls().pinsShown())).isZero();
    }

    private static void save(String name) throws Exception {
        Thread.sleep(1000);
        JComponent c = frame.dressing();
        BufferedImage img = Edt.call(() -> {
            BufferedImage i = new BufferedImage(c.getWidth(), c.getHeight(), BufferedImage.TYPE_INT_RGB);
            c.paint(i.getGraphics());
            return i;
        });
        Files.createDirectories(Path.of("target"));
        ImageIO.write(img, "png", Path.of("target", name).toFile());
    }
}
