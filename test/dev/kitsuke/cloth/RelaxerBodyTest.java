package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyContacts;
import dev.kitsuke.body.BoneSet;
import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.stream.Stream;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/** The relaxer against every body: collision, rigid fall far away, pins, determinism, allocation, un-flipping. */
class RelaxerBodyTest {
    static Stream<Path> bodies() {
        return ClothTestBodies.files();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void restShapeFarFromTheBodyOnlyFallsRigidly(Path file) {
        Body body = ClothTestBodies.body(file);
        float[] b = body.mesh().bounds(new float[6]);
        GridCloth g = GridCloth.sheet(20, 12, 0.01f, b[3] + 1, 1, 0);
        ClothState s = ClothState.of(g.model(), g.pos());
        RelaxParams p = RelaxParams.defaults();
        new Relaxer(g.model(), body, BoneSet.none(), p).relax(s, 100);
        for (int v = 0; v < g.model().vertexCount; v++) {
            assertThat(s.pos[3 * v] - g.pos()[3 * v]).isCloseTo(0f, within(2e-6f));
            assertThat(g.pos()[3 * v + 1] - s.pos[3 * v + 1]).isCloseTo(100 * p.gravityStep(), within(2e-5f));
            assertThat(s.pos[3 * v + 2] - g.pos()[3 * v + 2]).isCloseTo(0f, within(2e-6f));
            assertThat(s.contact[v]).isFalse();
        }
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void torsoTubeRelaxesOutOfTheBodyWithSmallStrain(Path file) {
        Body body = ClothTestBodies.body(file);
        GridCloth g = ClothTestBodies.torsoTube(body, 100, 20);
        ClothState s = ClothState.of(g.model(), g.pos());
        ClothQuality before = ClothQuality.measure(g.model(), s.pos, body, null);
        // the starting circle cuts into the sides of the trunk
        assertThat(before.penetratingVertices()).isGreaterThan(50);
        new Relaxer(g.model(), body, BoneSet.none(), RelaxParams.defaults()).relax(s, 300);
        ClothQuality q = ClothQuality.measure(g.model(), s.pos, body, null);
        assertThat(q.nanVertices()).isZero();
        assertThat(q.penetratingVertices()).isZero();
        assertThat(q.crossingEdges()).isZero();
        assertThat(q.flippedTriangles()).isZero();
        // a round tube of constant girth draped on a trunk: wrinkles and gravity leave a little strain
        assertThat(q.edgeStrainMax()).isLessThan(0.2);
        assertThat(q.edgeStrainMean()).isLessThan(0.035);
        int touching = 0;
        for (boolean c : s.contact) if (c) touching++;
        assertThat(touching).isGreaterThan(g.model().vertexCount / 10);
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void pinnedVerticesNeverMoveOnTheBody(Path file) {
        Body body = ClothTestBodies.body(file);
        GridCloth g = ClothTestBodies.torsoTube(body, 80, 16);
        ClothState s = ClothState.of(g.model(), g.pos());
        for (int i = 0; i < 80; i += 4) s.pinned[15 * 80 + i] = true;
        s.pinned[5 * 80 + 7] = true;
        float[] start = s.pos.clone();
        new Relaxer(g.model(), body, BoneSet.none(), RelaxParams.defaults().withGravityStep(0.0005f)).relax(s, 150);
        int moved = 0;
        for (int v = 0; v < g.model().vertexCount; v++) {
            boolean same = s.pos[3 * v] == start[3 * v] && s.pos[3 * v + 1] == start[3 * v + 1] && s.pos[3 * v + 2] == start[3 * v + 2];
            if (s.pinned[v]) assertThat(same).as("pinned vertex %d", v).isTrue();
            else if (!same) moved++;
        }
        assertThat(moved).isGreaterThan(g.model().vertexCount / 2);
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void twoRunsAreBitIdentical(Path file) {
        Body body = ClothTestBodies.body(file);
        ClothState a = settle(body, 60), b = settle(body, 60);
        assertThat(Arrays.equals(a.pos, b.pos)).isTrue();
        assertThat(Arrays.equals(a.bodyTri, b.bodyTri)).isTrue();
        assertThat(Arrays.equals(a.contact, b.contact)).isTrue();
    }

    private static ClothState settle(Body body, int iterations) {
        GridCloth g = ClothTestBodies.torsoTube(body, 60, 12);
        ClothState s = ClothState.of(g.model(), g.pos());
        new Relaxer(g.model(), body, BoneSet.none(), RelaxParams.defaults()).relax(s, iterations);
        return s;
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void frontSideFacingTheBodyTurnsBackOut(Path file) {
        Body body = ClothTestBodies.body(file);
        GridCloth tube = ClothTestBodies.torsoTube(body, 60, 12);
        ClothState s = ClothState.of(tube.model(), tube.pos());
        Relaxer r = new Relaxer(tube.model(), body, BoneSet.none(), RelaxParams.defaults().withGravityStep(0));
        r.relax(s, 100);
        assertThat(ClothQuality.measure(tube.model(), s.pos, body, null).flippedTriangles()).isZero();
        // fold one vertex of a row over its neighbour: the triangles around it turn their front to the body
        int v = 6 * 60 + 30, w = 6 * 60 + 32;
        float[] p = s.pos;
        float[] cl = s.closest, n = s.normal;
        for (int k = 0; k < 3; k++) p[3 * v + k] = p[3 * w + k] + (cl[3 * w + k] + 0.004f * n[3 * w + k] - p[3 * w + k]);
        int flipped = ClothQuality.measure(tube.model(), s.pos, body, null).flippedTriangles();
        assertThat(flipped).isGreaterThan(0);
        r.relax(s, 200);
        ClothQuality q = ClothQuality.measure(tube.model(), s.pos, body, null);
        assertThat(q.flippedTriangles()).isZero();
        assertThat(q.penetratingVertices()).isZero();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void bonesPushACrossingSheetOutOfTheirCapsules(Path file) {
        Body body = ClothTestBodies.body(file);
        BoneSet bones = BoneSet.fit(body);
        // a sheet along the first bone, its plane at half the radius from the axis: it slices the capsule
        dev.kitsuke.body.Bone bone = bones.bones().get(0);
        double ux = bone.bx() - bone.ax(), uy = bone.by() - bone.ay(), uz = bone.bz() - bone.az();
        double ul = Math.sqrt(ux * ux + uy * uy + uz * uz);
        ux /= ul;
        uy /= ul;
        uz /= ul;
        // w: perpendicular to the axis; v = u x w spans the sheet with u
        double wx = -uz, wy = 0, wz = ux;
        if (wx * wx + wz * wz < 0.1) {
            wx = 0;
            wy = uz;
            wz = -uy;
        }
        double wl = Math.sqrt(wx * wx + wy * wy + wz * wz);
        wx /= wl;
        wy /= wl;
        wz /= wl;
        double vx = uy * wz - uz * wy, vy = uz * wx - ux * wz, vz = ux * wy - uy * wx;
        float r = bone.radius();
        double cx = (bone.ax() + bone.bx()) / 2 + 0.5 * r * wx, cy = (bone.ay() + bone.by()) / 2 + 0.5 * r * wy, cz = (bone.az() + bone.bz()) / 2 + 0.5 * r * wz;
        int nu = 21, nvv = 9;
        float h = 0.01f;
        GridCloth g = GridCloth.sheet(nu, nvv, h, 0, 0, 0);
        float[] start = g.pos().clone();
        for (int k = 0; k < nu * nvv; k++) {
            double x = g.pos()[3 * k] - (nu - 1) * h / 2.0, y = g.pos()[3 * k + 1] - (nvv - 1) * h / 2.0;
            start[3 * k] = (float) (cx + x * vx + y * ux);
            start[3 * k + 1] = (float) (cy + x * vy + y * uy);
            start[3 * k + 2] = (float) (cz + x * vz + y * uz);
        }
        ClothState s = ClothState.of(g.model(), start);
        assertThat(bones.countEdgesThrough(s.pos, g.model().edges, g.model().edgeCount())).isGreaterThan(0);
        new Relaxer(g.model(), null, bones, RelaxParams.defaults().withGravityStep(0)).relax(s, 60);
        assertThat(bones.countEdgesThrough(s.pos, g.model().edges, g.model().edgeCount())).isZero();
        assertThat(ClothQuality.measure(g.model(), s.pos, null, bones).nanVertices()).isZero();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void anIterationWithCollisionAllocatesNothing(Path file) {
        Body body = ClothTestBodies.body(file);
        GridCloth g = ClothTestBodies.torsoTube(body, 60, 12);
        ClothState s = ClothState.of(g.model(), g.pos());
        Relaxer r = new Relaxer(g.model(), body, BoneSet.fit(body), RelaxParams.defaults());
        // warm up: JIT compilation happens on its own threads, but the first calls may load classes here
        r.relax(s, 1500);
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long id = Thread.currentThread().getId();
        long before = mx.getThreadAllocatedBytes(id);
        r.relax(s, 300);
        long after = mx.getThreadAllocatedBytes(id);
        // slack for the measuring calls themselves; one allocation per iteration would exceed it
        assertThat(after - before).isLessThan(1024);
        assertThat(BodyContacts.countInside(body, s.pos, g.model().vertexCount)).isZero();
    }
}
