package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.project.Project;
import dev.kitsuke.ui.view3d.BoneTool3D;
import java.awt.event.ActionEvent;
import java.awt.event.MouseEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import javax.imageio.ImageIO;
import javax.swing.AbstractButton;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import org.joml.Vector3f;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/** Editing bones with the mouse in the real window: select, delete, place, resize, undo, save (needs a display). */
@Tag("gui")
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class BoneGuiTest {
    private static MainFrame frame;

    @BeforeAll
    static void open() throws Exception {
        frame = GuiFrames.openDefaultScene();
    }

    @AfterAll
    static void close() throws Exception {
        Thread.sleep(1000);
        GuiFrames.close(frame);
    }

    private static Vector3f screen(float x, float y, float z) throws Exception {
        JComponent view = frame.view3d();
        return Edt.call(() -> frame.view3d().camera().update(view.getWidth(), view.getHeight()).project(x, y, z, new Vector3f()));
    }

    private static void click(Vector3f at) throws Exception {
        JComponent view = frame.view3d();
        for (int id : new int[] {MouseEvent.MOUSE_PRESSED, MouseEvent.MOUSE_RELEASED}) {
            SwingUtilities.invokeAndWait(() -> view.dispatchEvent(new MouseEvent(view, id, System.currentTimeMillis(), 0,
                    Math.round(at.x), Math.round(at.y), 1, false, MouseEvent.BUTTON1)));
        }
    }

    private static List<Bone> bones() throws Exception {
        return Edt.call(() -> frame.dressing().boneControls().bones().bones());
    }

    private static void key(String name) throws Exception {
        SwingUtilities.invokeAndWait(() -> frame.dressing().getActionMap().get(name).actionPerformed(new ActionEvent(frame.dressing(), 0, name)));
    }

    @Test
    @Order(1)
    void aBoneIsReplacedWithTwoClicksResizedDeletedUndoneAndSaved(@TempDir Path dir) throws Exception {
        AbstractButton toggle = Edt.call(() -> GuiFrames.button(frame.dressing(), "Edit bones"));
        assertThat(toggle).as("the Edit bones button").isNotNull();
        SwingUtilities.invokeAndWait(toggle::doClick);
        assertThat(Edt.call(() -> frame.view3d().tool())).isInstanceOf(BoneTool3D.class);
        List<Bone> fitted = bones();
        int arm = 0;
        while (!fitted.get(arm).name().startsWith("upperarm")) arm++;
        Bone old = fitted.get(arm);
        // select the upper arm by a click on its middle, and delete it
        click(screen((old.ax() + old.bx()) / 2, (old.ay() + old.by()) / 2, (old.az() + old.bz()) / 2));
        assertThat(Edt.call(() -> frame.dressing().boneControls().tool().selected())).isEqualTo(arm);
        key("delete");
        assertThat(bones()).hasSize(fitted.size() - 1).doesNotContain(old);
        // place a new one at its ends with two clicks
        click(screen(old.ax(), old.ay(), old.az()));
        click(screen(old.bx(), old.by(), old.bz()));
        List<Bone> placed = bones();
        assertThat(placed).hasSize(fitted.size());
        Bone added = placed.get(placed.size() - 1);
        assertThat(added.name()).isEqualTo("bone.1");
        assertThat(frame.dressing().history().getUndoPresentationName()).isEqualTo("Undo Place bone");
        // a bone inside the arm: its ends within a few centimetres of the fitted one's
        assertThat(new Vector3f(added.ax(), added.ay(), added.az()).distance(old.ax(), old.ay(), old.az())).isLessThan(0.05f);
        assertThat(new Vector3f(added.bx(), added.by(), added.bz()).distance(old.bx(), old.by(), old.bz())).isLessThan(0.05f);
        key("bone-thicker");
        Bone thicker = bones().get(placed.size() - 1);
        assertThat(thicker.radius()).isGreaterThan(added.radius());
        // the project gathers the edited bones
        Project p = Edt.call(() -> new ProjectState().gather(frame, dir.resolve("p.kitsuke")));
        assertThat(p.bones().bones()).hasSize(fitted.size());
        assertThat(p.bones().bones().get(fitted.size() - 1).radius()).isEqualTo(thicker.radius());
        Thread.sleep(300);
        java.awt.image.BufferedImage shot = Edt.call(() -> frame.view3d().capture());
        if (shot != null) ImageIO.write(shot, "png", Path.of("target", "bone-edit.png").toFile());
        // each edit is one undo step: thicker, place, delete
        Edt.call(frame.history()::undoStep);
        assertThat(bones().get(placed.size() - 1).radius()).isEqualTo(added.radius());
        Edt.call(frame.history()::undoStep);
        assertThat(bones()).hasSize(fitted.size() - 1);
        Edt.call(frame.history()::undoStep);
        assertThat(bones()).isEqualTo(fitted);
        Edt.call(frame.history()::redoStep);
        assertThat(bones()).hasSize(fitted.size() - 1);
        // the default body has no file to save a sidecar beside: a message, no file
        SwingUtilities.invokeAndWait(() -> frame.dressing().boneControls().saveSidecar());
        try (var files = Files.list(dir)) {
            assertThat(files.filter(f -> f.toString().endsWith(".bones.json"))).isEmpty();
        }
        SwingUtilities.invokeAndWait(toggle::doClick);
        assertThat(Edt.call(() -> frame.view3d().tool())).as("no tool: there is no garment to drag").isNull();
    }

    /** After the test on the default body: this one opens another. */
    @Test
    @Order(2)
    void saveBonesAsSidecarWritesThemBesideTheBodyFile(@TempDir Path dir) throws Exception {
        Path shared = Path.of("..", "shared", "models", "makehuman-default-apose.obj");
        Assumptions.assumeTrue(Files.exists(shared), "no ../shared models");
        Path obj = Files.copy(shared, dir.resolve("figure.obj"));
        Edt.call(() -> frame.openBody(obj)).get();
        for (int i = 0; i < 100 && Edt.call(() -> frame.dressing().scene().bodyFile()) == null; i++) Thread.sleep(50);
        BoneControls c = frame.dressing().boneControls();
        List<Bone> own = bones();
        SwingUtilities.invokeAndWait(() -> {
            if (!c.isOn()) c.edit.setOn(true);
            c.tool().select(0);
        });
        key("bone-thinner");
        List<Bone> edited = bones();
        assertThat(edited.get(0).radius()).isLessThan(own.get(0).radius());
        SwingUtilities.invokeAndWait(c::saveSidecar);
        Path sidecar = dir.resolve("figure.bones.json");
        assertThat(sidecar).exists();
        List<Bone> back = BoneSet.load(sidecar).bones();
        assertThat(back).hasSize(edited.size());
        for (int i = 0; i < back.size(); i++) {
            assertThat(back.get(i).name()).isEqualTo(edited.get(i).name());
            assertThat(back.get(i).radius()).isCloseTo(edited.get(i).radius(), org.assertj.core.data.Offset.offset(6e-5f));
        }
        SwingUtilities.invokeAndWait(() -> c.edit.setOn(false));
    }
}
