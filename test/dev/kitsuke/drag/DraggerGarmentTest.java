package dev.kitsuke.drag;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.Relaxer;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import dev.kitsuke.wrap.Wrapper;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Locale;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/** Drags on the default T-shirt wrapped on the default body (coarse, 2 cm edges, to stay quick). */
class DraggerGarmentTest {
    private static final double EDGE = 0.02;
    private static Body body;
    private static BoneSet bones;
    private static WrapRequest request;
    private static WrapResult dressed;
    private static int front;
    private static int back;
    private static int leftSleeve;
    private static int rightSleeve;

    @BeforeAll
    static void wrap() {
        body = BodyLoader.loadDefault(new ArrayList<>());
        bones = BoneSet.load(Path.of(System.getProperty("user.dir")).resolve("models/makehuman-default-apose.bones.json"));
        DefaultScene scene = DefaultScene.create();
        request = WrapRequest.of(body, bones, scene.pattern(), scene.bodyStrokes(), EDGE).withRelaxIterations(60);
        dressed = Wrapper.wrap(request, WrapListener.NONE);
        var pieces = scene.pattern().pieces();
        for (int i = 0; i < pieces.size(); i++) {
            switch (pieces.get(i).name()) {
                case "front" -> front = i;
                case "back" -> back = i;
                case "left sleeve" -> leftSleeve = i;
                case "right sleeve" -> rightSleeve = i;
                default -> { }
            }
        }
    }

    private static ClothModel model() {
        return dressed.model();
    }

    private static Relaxer relaxer() {
        return new Relaxer(model(), body, bones, request.params());
    }

    /** The vertex of the front piece nearest to the centre front at the given height. */
    private static int frontVertex(float y) {
        return Pins.nearestVertex(dressed.state().pos, 0, y, 0.3f);
    }

    private static boolean[] pieceVertices(int piece) {
        PatternMesh m = dressed.mesh();
        boolean[] in = new boolean[m.vertexCount()];
        for (int f = 0; f < m.triangleCount(); f++) {
            if (m.triPiece()[f] != piece) continue;
            for (int k = 0; k < 3; k++) in[m.tri()[3 * f + k]] = true;
        }
        return in;
    }

    /** Vertices shared by the two pieces (the seam between them). */
    private static boolean[] seam(int a, int b) {
        boolean[] pa = pieceVertices(a), pb = pieceVertices(b);
        boolean[] out = new boolean[pa.length];
        for (int v = 0; v < pa.length; v++) out[v] = pa[v] && pb[v];
        return out;
    }

    private static double meanDisplacement(float[] before, float[] after, boolean[] which) {
        double sum = 0;
        int n = 0;
        for (int v = 0; v < which.length; v++) {
            if (!which[v]) continue;
            sum += distance(before, after, v);
            n++;
        }
        return sum / n;
    }

    private static double distance(float[] a, float[] b, int v) {
        double dx = a[3 * v] - b[3 * v], dy = a[3 * v + 1] - b[3 * v + 1], dz = a[3 * v + 2] - b[3 * v + 2];
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }

    private static float[] below(ClothState s, int v, float dy) {
        return new float[] {s.pos[3 * v], s.pos[3 * v + 1] - dy, s.pos[3 * v + 2]};
    }

    private static ClothState drag(ClothState s, int v, float[] to, DragMode mode, PinMode pins) {
        DragStroke.perform(new Dragger(model(), relaxer()), s, body, v, to, mode, pins, 20);
        return s;
    }

    private static void report(String what, ClothQuality q) {
        System.out.printf(Locale.ROOT, "%s: strain max %.4f mean %.4f, penetrating %d, crossing %d, flipped %d, NaN %d, bone-crossing %d%n",
                what, q.edgeStrainMax(), q.edgeStrainMean(), q.penetratingVertices(), q.crossingEdges(), q.flippedTriangles(),
                q.nanVertices(), q.boneCrossingEdges());
    }

    @Test
    void aDownwardSurfaceDragAtTheFrontMovesTheBackWhereAVertexDragHardlyDoes() {
        int g = frontVertex(1.10f);
        float[] start = dressed.state().pos.clone();
        float[] to = below(dressed.state(), g, 0.10f);
        ClothState surface = drag(dressed.state().copy(), g, to, DragMode.SURFACE, PinMode.ATTENUATED);
        ClothState vertex = drag(dressed.state().copy(), g, to, DragMode.VERTEX, PinMode.ATTENUATED);
        double backSurface = meanDisplacement(start, surface.pos, pieceVertices(back));
        double backVertex = meanDisplacement(start, vertex.pos, pieceVertices(back));
        System.out.printf(Locale.ROOT, "10 cm down at the front: grabbed moved %.4f m; back mean displacement surface %.4f m, vertex %.4f m%n",
                distance(start, surface.pos, g), backSurface, backVertex);
        report("after surface drag", ClothQuality.measure(model(), surface.pos, body, bones));
        report("after vertex drag", ClothQuality.measure(model(), vertex.pos, body, bones));
        // the whole garment slides down: the back follows the front by at least 8 of the 10 cm
        assertThat(backSurface).isGreaterThanOrEqualTo(0.08);
        assertThat(backVertex).isLessThan(0.01);
    }

    @Test
    void surfaceDragsKeepPinsStillAndTheClothFiniteAndOutsideTheBody() {
        ClothState s = dressed.state().copy();
        int[] pins = {Pins.pin(s, 0.12f, 0.95f, -0.3f), Pins.pin(s, -0.12f, 0.95f, -0.3f), Pins.pin(s, 0.15f, 1.0f, 0.3f)};
        float[] start = s.pos.clone();
        int g = frontVertex(1.15f);
        drag(s, g, below(s, g, 0.10f), DragMode.SURFACE, PinMode.ATTENUATED);
        // then sideways, turning the garment around the body
        drag(s, g, new float[] {s.pos[3 * g] + 0.08f, s.pos[3 * g + 1], s.pos[3 * g + 2]}, DragMode.SURFACE, PinMode.ATTENUATED);
        for (int p : pins) {
            assertThat(s.pinned[p]).isTrue();
            assertThat(new float[] {s.pos[3 * p], s.pos[3 * p + 1], s.pos[3 * p + 2]})
                    .containsExactly(start[3 * p], start[3 * p + 1], start[3 * p + 2]);
        }
        ClothQuality q = ClothQuality.measure(model(), s.pos, body, bones);
        report("wrapped", dressed.quality());
        report("after two pinned surface drags", q);
        assertThat(q.nanVertices()).isZero();
        assertThat(q.penetratingVertices()).isZero();
        // 10 cm down and 8 cm across against three pins: where that stretched the cloth it springs back at
        // mouse-up, but the grabbed point stays well away from where it was
        assertThat(distance(start, s.pos, g)).isGreaterThan(0.06);
    }

    @Test
    void attenuatedPinsDistortTheClothNextToThePinsLessThanNaivePins() {
        ClothState base = dressed.state().copy();
        Pins.pin(base, 0.08f, 1.0f, 0.3f);
        Pins.pin(base, -0.08f, 1.0f, 0.3f);
        Pins.pin(base, 0f, 1.0f, 0.3f);
        int g = frontVertex(1.18f);
        float[] to = below(base, g, 0.08f);
        ClothState attenuated = drag(base.copy(), g, to, DragMode.SURFACE, PinMode.ATTENUATED);
        ClothState naive = drag(base.copy(), g, to, DragMode.SURFACE, PinMode.NAIVE);
        PinDistortion before = PinDistortion.measure(model(), base.pos, base.pinned, 0.04);
        PinDistortion a = PinDistortion.measure(model(), attenuated.pos, base.pinned, 0.04);
        PinDistortion n = PinDistortion.measure(model(), naive.pos, base.pinned, 0.04);
        System.out.printf(Locale.ROOT, "edge strain within 4 cm of 3 pins (%d edges): before max %.4f mean %.4f; attenuated max %.4f mean %.4f; naive max %.4f mean %.4f%n",
                a.edges(), before.strainMax(), before.strainMean(), a.strainMax(), a.strainMean(), n.strainMax(), n.strainMean());
        assertThat(a.edges()).isGreaterThan(10);
        assertThat(a.strainMean()).isLessThan(n.strainMean());
        assertThat(a.strainMax()).isLessThan(n.strainMax());
    }

    @Test
    void aRowOfPinsAroundTheArmholeKeepsThatSleeveStill() {
        ClothState s = dressed.state().copy();
        boolean[] row = seam(rightSleeve, front), rowBack = seam(rightSleeve, back);
        for (int v = 0; v < row.length; v++) s.pinned[v] = row[v] || rowBack[v];
        assertThat(Pins.count(s.pinned)).isGreaterThan(10);
        float[] start = s.pos.clone();
        int g = frontVertex(1.10f);
        DependencyTree tree = DragStroke.perform(new Dragger(model(), relaxer()), s, body, g, below(s, g, 0.10f), DragMode.SURFACE, PinMode.ATTENUATED, 20);
        boolean[] sleeve = pieceVertices(rightSleeve);
        for (int v = 0; v < sleeve.length; v++) {
            if (sleeve[v] && !s.pinned[v]) assertThat(tree.parent[v]).as("sleeve vertex %d is cut off", v).isEqualTo(-1);
        }
        double held = meanDisplacement(start, s.pos, sleeve), free = meanDisplacement(start, s.pos, pieceVertices(leftSleeve));
        System.out.printf(Locale.ROOT, "armhole pin row: pinned sleeve mean displacement %.4f m, other sleeve %.4f m%n", held, free);
        assertThat(held).isLessThan(0.005);
        assertThat(free).isGreaterThan(0.02);
    }

    @Test
    void theSameDragTwiceGivesBitIdenticalPositions() {
        int g = frontVertex(1.10f);
        float[] to = below(dressed.state(), g, 0.05f);
        float[] a = drag(dressed.state().copy(), g, to, DragMode.SURFACE, PinMode.ATTENUATED).pos;
        float[] b = drag(dressed.state().copy(), g, to, DragMode.SURFACE, PinMode.ATTENUATED).pos;
        assertThat(b).containsExactly(a);
    }

    @Test
    void aRigidDragTranslatesTheWholeClothBeforeRelaxation() {
        ClothState s = dressed.state().copy();
        float[] start = s.pos.clone();
        Dragger d = new Dragger(model(), relaxer(), 0);
        d.grab(s, frontVertex(1.10f), DragMode.RIGID, PinMode.ATTENUATED);
        d.moveBy(s, 0.01f, -0.02f, 0);
        for (int v = 0; v < model().vertexCount; v++) {
            assertThat(s.pos[3 * v + 1] - start[3 * v + 1]).isCloseTo(-0.02f, org.assertj.core.api.Assertions.within(1e-5f));
        }
        assertThat(meanDisplacement(start, s.pos, pieceVertices(back))).isGreaterThan(0.022);
    }

    @Test
    void theComparisonModesMoveTheBackAsFigure5Says() {
        int g = frontVertex(1.10f);
        float[] start = dressed.state().pos;
        float[] to = below(dressed.state(), g, 0.10f);
        double[] back = new double[DragMode.values().length];
        for (DragMode mode : DragMode.values()) {
            ClothState s = drag(dressed.state().copy(), g, to, mode, PinMode.ATTENUATED);
            back[mode.ordinal()] = meanDisplacement(start, s.pos, pieceVertices(DraggerGarmentTest.back));
            System.out.printf(Locale.ROOT, "mode %s: back mean displacement %.4f m; ", mode, back[mode.ordinal()]);
            report("quality", ClothQuality.measure(model(), s.pos, body, bones));
        }
        // a rigid drag carries the back along in full (less what collision takes back); a vertex drag leaves it
        assertThat(back[DragMode.RIGID.ordinal()]).isGreaterThan(0.08);
        assertThat(back[DragMode.CLOTH_SURFACE.ordinal()]).isGreaterThan(5 * back[DragMode.VERTEX.ordinal()]);
    }
}
