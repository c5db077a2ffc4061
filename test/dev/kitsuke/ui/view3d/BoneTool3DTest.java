package dev.kitsuke.ui.view3d;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.RayHits;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.ViewPreset;
import java.awt.event.MouseEvent;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import javax.swing.JPanel;
import org.joml.Vector3f;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** The bone gesture on the default body, through a front camera: clicks, end drags, radius, sidecar. */
class BoneTool3DTest {
    private static Body body;
    private static BoneSet fitted;
    private final Camera camera = new Camera();
    private final JPanel source = new JPanel();
    private final List<Bone> bones = new ArrayList<>();
    private final List<String> events = new ArrayList<>();
    private final BoneTool3D tool = new BoneTool3D(() -> body, () -> bones, new BoneTool3D.Listener() {
        @Override
        public void placed(Bone b) {
            bones.add(b);
            events.add("placed");
        }

        @Override
        public void moved(int index, Bone after) {
            bones.set(index, after);
            events.add("moved " + index);
        }

        @Override
        public void resize(boolean thicker) {
            events.add(thicker ? "thicker" : "thinner");
        }

        @Override
        public void selected(int index) {
            events.add("selected " + index);
        }

        @Override
        public void message(String line) {
            events.add(line);
        }
    });

    @BeforeAll
    static void load() {
        body = BodyLoader.loadDefault(new ArrayList<>());
        fitted = BoneSet.fit(body);
    }

    BoneTool3DTest() {
        camera.frame(body.bounds(new float[6]));
        camera.preset(ViewPreset.FRONT);
        camera.update(700, 900);
    }

    private Bone upperArm() {
        return fitted.bones().stream().filter(b -> b.name().startsWith("upperarm")).findFirst().orElseThrow();
    }

    private Vector3f screen(float x, float y, float z) {
        return camera.project(x, y, z, new Vector3f());
    }

    private void click(Vector3f at) {
        press(at);
        tool.released(event(MouseEvent.MOUSE_RELEASED, at), camera);
    }

    private void press(Vector3f at) {
        tool.pressed(event(MouseEvent.MOUSE_PRESSED, at), camera);
    }

    private MouseEvent event(int id, Vector3f at) {
        return new MouseEvent(source, id, 0L, 0, Math.round(at.x), Math.round(at.y), 1, false, MouseEvent.BUTTON1);
    }

    /** The midpoint of the first and last hits under a pixel, computed here from the ray. */
    private Vector3f expectedMidpoint(Vector3f pixel) {
        Vector3f o = new Vector3f(), d = new Vector3f();
        camera.ray(Math.round(pixel.x), Math.round(pixel.y), o, d);
        RayHits h = new RayHits();
        int n = body.raycast(o.x, o.y, o.z, d.x, d.y, d.z, h);
        assertThat(n).isGreaterThanOrEqualTo(2);
        return new Vector3f((h.x(0) + h.x(n - 1)) / 2, (h.y(0) + h.y(n - 1)) / 2, (h.z(0) + h.z(n - 1)) / 2);
    }

    private Bone placeAlongUpperArm() {
        Bone arm = upperArm();
        Vector3f a = screen(arm.ax(), arm.ay(), arm.az()), b = screen(arm.bx(), arm.by(), arm.bz());
        click(a);
        assertThat(tool.placing()).isTrue();
        click(b);
        assertThat(bones).hasSize(1);
        return bones.get(0);
    }

    @Test
    void twoClicksPlaceABoneBetweenTheTwoMidpointsInsideTheLimb() {
        Bone arm = upperArm();
        Vector3f pa = screen(arm.ax(), arm.ay(), arm.az()), pb = screen(arm.bx(), arm.by(), arm.bz());
        Bone placed = placeAlongUpperArm();
        Vector3f ea = expectedMidpoint(pa), eb = expectedMidpoint(pb);
        assertThat(new float[] {placed.ax(), placed.ay(), placed.az()}).containsExactly(new float[] {ea.x, ea.y, ea.z}, within(1e-6f));
        assertThat(new float[] {placed.bx(), placed.by(), placed.bz()}).containsExactly(new float[] {eb.x, eb.y, eb.z}, within(1e-6f));
        assertThat(tool.placing()).isFalse();
        // inside the body, and thin enough that its surface is inside at the ends too
        for (float t = 0; t <= 1; t += 0.25f) {
            assertThat(body.inside(placed.ax() + t * (placed.bx() - placed.ax()), placed.ay() + t * (placed.by() - placed.ay()),
                    placed.az() + t * (placed.bz() - placed.az()))).isTrue();
        }
        assertThat(placed.radius()).isBetween(BoneTool3D.MIN_RADIUS, 0.06f);
        assertThat(placed.length()).isGreaterThan(0.15f);
    }

    @Test
    void aClickOffTheBodyPlacesNothing() {
        click(new Vector3f(3, 3, 0));
        assertThat(tool.placing()).isFalse();
        assertThat(bones).isEmpty();
        assertThat(events).anyMatch(s -> s.startsWith("Click on the body"));
    }

    @Test
    void draggingAnEndMovesItToTheMidpointUnderTheCursor() {
        Bone placed = placeAlongUpperArm();
        Vector3f end = screen(placed.bx(), placed.by(), placed.bz());
        Bone fore = fitted.bones().stream().filter(b -> b.name().startsWith("forearm") && b.name().endsWith(upperArm().name().substring(8)))
                .findFirst().orElseThrow();
        Vector3f to = screen(fore.bx(), fore.by(), fore.bz());
        press(end);
        tool.dragged(event(MouseEvent.MOUSE_DRAGGED, new Vector3f((end.x + to.x) / 2, (end.y + to.y) / 2, 0)), camera);
        tool.dragged(event(MouseEvent.MOUSE_DRAGGED, to), camera);
        tool.released(event(MouseEvent.MOUSE_RELEASED, to), camera);
        assertThat(events).contains("moved 0");
        Bone moved = bones.get(0);
        Vector3f e = expectedMidpoint(to);
        assertThat(new float[] {moved.bx(), moved.by(), moved.bz()}).containsExactly(new float[] {e.x, e.y, e.z}, within(1e-6f));
        // end a and the radius stay
        assertThat(new float[] {moved.ax(), moved.ay(), moved.az(), moved.radius()})
                .containsExactly(placed.ax(), placed.ay(), placed.az(), placed.radius());
        assertThat(body.inside(moved.bx(), moved.by(), moved.bz())).isTrue();
    }

    @Test
    void aClickOnABoneSelectsIt() {
        Bone placed = placeAlongUpperArm();
        Vector3f mid = screen((placed.ax() + placed.bx()) / 2, (placed.ay() + placed.by()) / 2, (placed.az() + placed.bz()) / 2);
        click(mid);
        assertThat(tool.selected()).isZero();
        assertThat(tool.placing()).isFalse();
        assertThat(bones).hasSize(1);
        // the wheel over the selected bone changes its radius (up: thicker); away from it, the view zooms
        assertThat(tool.wheel(wheel(mid, -1), camera)).isTrue();
        assertThat(tool.wheel(wheel(mid, 1), camera)).isTrue();
        assertThat(tool.wheel(wheel(new Vector3f(3, 3, 0), -1), camera)).isFalse();
        assertThat(events).containsSubsequence("selected 0", "thicker", "thinner");
        assertThat(events).filteredOn(s -> s.startsWith("thi")).hasSize(2);
    }

    private java.awt.event.MouseWheelEvent wheel(Vector3f at, int rotation) {
        return new java.awt.event.MouseWheelEvent(source, java.awt.event.MouseEvent.MOUSE_WHEEL, 0L, 0, Math.round(at.x), Math.round(at.y), 0, false,
                java.awt.event.MouseWheelEvent.WHEEL_UNIT_SCROLL, 1, rotation);
    }

    @Test
    void theRadiusStaysPositiveAndBounded() {
        Bone b = new Bone("b", 0, 0, 0, 0, 1, 0, 0.02f);
        assertThat(BoneTool3D.resized(b, 1.15f).radius()).isEqualTo(0.023f, within(1e-6f));
        Bone thin = b;
        for (int i = 0; i < 100; i++) thin = BoneTool3D.resized(thin, 1 / 1.15f);
        assertThat(thin.radius()).isEqualTo(BoneTool3D.MIN_RADIUS);
        assertThat(BoneTool3D.resized(b, 0).radius()).isEqualTo(BoneTool3D.MIN_RADIUS);
        assertThat(BoneTool3D.resized(b, Float.NaN).radius()).isEqualTo(0.02f);
        assertThat(BoneTool3D.resized(b, 1e9f).radius()).isEqualTo(BoneTool3D.MAX_RADIUS);
    }

    @Test
    void placedBonesWrittenAsASidecarReadBackEqual(@TempDir Path dir) throws Exception {
        Bone placed = placeAlongUpperArm();
        List<Bone> list = new ArrayList<>(fitted.bones());
        list.add(new Bone("bone.1", placed.ax(), placed.ay(), placed.az(), placed.bx(), placed.by(), placed.bz(), placed.radius()));
        Path sidecar = BoneSet.sidecarFor(dir.resolve("body.obj"));
        assertThat(sidecar.getFileName().toString()).isEqualTo("body.bones.json");
        new BoneSet(list).save(sidecar);
        BoneSet back = BoneSet.load(sidecar);
        assertThat(back.bones()).hasSize(list.size());
        for (int i = 0; i < list.size(); i++) {
            Bone w = list.get(i), r = back.bones().get(i);
            assertThat(r.name()).isEqualTo(w.name());
            assertThat(new float[] {r.ax(), r.ay(), r.az(), r.bx(), r.by(), r.bz(), r.radius()})
                    .containsExactly(new float[] {w.ax(), w.ay(), w.az(), w.bx(), w.by(), w.bz(), w.radius()}, within(6e-5f));
        }
        // written again, the file is the same bytes
        byte[] first = Files.readAllBytes(sidecar);
        back.save(sidecar);
        assertThat(Files.readAllBytes(sidecar)).isEqualTo(first);
    }
}
