package dev.kitsuke.body;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.io.BadInputException;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/** Capsule bones: the fit, the sidecar, and the push-out of points and edges. */
class BoneSetTest {
    private static final List<String> NAMES = List.of("spine", "neck", "upperarm.L", "forearm.L", "upperarm.R",
            "forearm.R", "thigh.L", "shin.L", "thigh.R", "shin.R");

    static Stream<Path> bodies() {
        return TestBodies.files();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void fittedBonesLieInsideOnePerLimbSegmentOnTheRightSides(Path file) {
        Body body = TestBodies.body(file);
        BoneSet bones = BoneSet.fit(body);
        assertThat(bones.bones()).extracting(Bone::name).containsExactlyElementsOf(NAMES);
        assertEveryCapsuleInside(body, bones);
        Map<String, Bone> by = bones.bones().stream().collect(Collectors.toMap(Bone::name, b -> b, (a, b) -> a, TreeMap::new));
        float[] bb = body.bounds(new float[6]);
        float h = bb[4] - bb[1];
        for (Bone b : bones.bones()) {
            float mx = 0.5f * (b.ax() + b.bx());
            // the body's left is +X
            if (b.name().endsWith(".L")) assertThat(Math.min(b.ax(), b.bx())).as(b.name()).isGreaterThan(0);
            if (b.name().endsWith(".R")) assertThat(Math.max(b.ax(), b.bx())).as(b.name()).isLessThan(0);
            if (!b.name().contains(".")) assertThat(Math.abs(mx)).as(b.name()).isLessThan(0.02f * h);
            assertThat(b.length()).as(b.name()).isGreaterThan(0.04f * h);
            assertThat(b.radius()).as(b.name()).isGreaterThan(0.004f * h);
        }
        for (String side : List.of(".L", ".R")) {
            Bone upper = by.get("upperarm" + side), fore = by.get("forearm" + side);
            Bone thigh = by.get("thigh" + side), shin = by.get("shin" + side);
            // segments in order down each limb, and joined at the elbow and knee
            assertThat(fore.by()).isLessThan(upper.ay());
            assertThat(Math.abs(fore.bx())).isGreaterThan(Math.abs(upper.ax()));
            assertThat(shin.by()).isLessThan(thigh.by()).isLessThan(thigh.ay());
            assertThat(dist(thigh.bx(), thigh.by(), thigh.bz(), shin.ax(), shin.ay(), shin.az())).isLessThan(0.02f * h);
            assertThat(dist(upper.bx(), upper.by(), upper.bz(), fore.ax(), fore.ay(), fore.az())).isLessThan(0.05f * h);
            assertThat(shin.by()).isLessThan(bb[1] + 0.15f * h);
        }
        assertThat(by.get("neck").ay()).isGreaterThan(by.get("spine").ay());
    }

    @Test
    void theDefaultBodysSidecarLiesInsideIt() {
        Body body = TestBodies.defaultBody();
        BoneSet bones = BoneSet.load(TestBodies.root().resolve("models/makehuman-default-apose.bones.json"));
        assertThat(bones.bones()).extracting(Bone::name).containsExactlyInAnyOrderElementsOf(NAMES);
        assertEveryCapsuleInside(body, bones);
        List<String> warnings = new ArrayList<>();
        BoneSet same = BoneSet.loadOrFit(TestBodies.root().resolve("models/makehuman-default-apose.obj"), body, warnings);
        assertThat(same.bones()).hasSize(10);
        assertThat(warnings).isEmpty();
    }

    @Test
    void fitsAtPoseToo() {
        Body body = tPose(TestBodies.defaultBody());
        BoneSet bones = BoneSet.fit(body);
        assertThat(bones.bones()).extracting(Bone::name).containsExactlyElementsOf(NAMES);
        assertEveryCapsuleInside(body, bones);
        for (Bone b : bones.bones()) {
            if (!b.name().startsWith("upperarm") && !b.name().startsWith("forearm")) continue;
            // the arms now stretch out sideways: far more across than down
            assertThat(Math.abs(b.bx() - b.ax())).as(b.name()).isGreaterThan(3 * Math.abs(b.by() - b.ay()));
            assertThat(b.length()).as(b.name()).isGreaterThan(0.1f);
        }
    }

    /**
     * The default A-pose body with its arms raised 45 degrees about the shoulders to a T-pose (a
     * smooth blend across the armpit, so the mesh stays one piece).
     */
    private static Body tPose(Body a) {
        float[] p = a.mesh().pos.clone();
        for (int i = 0; i < p.length; i += 3) {
            float x = Math.abs(p[i]), y = p[i + 1];
            double w = y > 0.95f ? Math.max(0, Math.min(1, (x - 0.15) / 0.1)) : x > 0.3f ? 1 : 0;
            if (w == 0) continue;
            w = w * w * (3 - 2 * w);
            double angle = Math.signum(p[i]) * Math.toRadians(45) * w, sx = Math.signum(p[i]) * 0.17, sy = 1.30;
            double dx = p[i] - sx, dy = y - sy;
            p[i] = (float) (sx + Math.cos(angle) * dx - Math.sin(angle) * dy);
            p[i + 1] = (float) (sy + Math.sin(angle) * dx + Math.cos(angle) * dy);
        }
        return new Body(new dev.kitsuke.mesh.TriMesh(p, a.mesh().tri));
    }

    private static void assertEveryCapsuleInside(Body body, BoneSet bones) {
        for (Bone b : bones.bones()) {
            int outside = 0;
            for (float[] q : CapsuleSampler.surface(b, 16, 24)) if (!body.inside(q[0], q[1], q[2])) outside++;
            assertThat(outside).as("%s: capsule surface samples outside the body", b.name()).isZero();
        }
    }

    @Test
    void sidecarRoundTrips(@TempDir Path dir) throws IOException {
        BoneSet bones = new BoneSet(List.of(new Bone("spine", 0, 1, 0, 0, 1.4f, 0.01f, 0.05f),
                new Bone("neck", 0, 1.4f, 0.01f, 0, 1.5f, 0.02f, 0.03f)));
        Path f = dir.resolve("body.bones.json");
        bones.save(f);
        BoneSet back = BoneSet.load(f);
        assertThat(back.bones()).hasSize(2);
        assertThat(back.bones().get(1).name()).isEqualTo("neck");
        assertThat(back.bones().get(1).by()).isEqualTo(1.5f);
        assertThat(back.bones().get(0).radius()).isEqualTo(0.05f);
        assertThat(BoneSet.sidecarFor(dir.resolve("body.obj"))).isEqualTo(f);
    }

    @Test
    void badSidecarsGiveClearMessages(@TempDir Path dir) throws IOException {
        assertBad(dir, "{\"bones\": [ {\"name\": \"a\", ", "bad.bones.json: line 1, column 13", "the JSON ends before the object that starts there is closed");
        assertBad(dir, "[]", "bad.bones.json", "not a JSON object");
        assertBad(dir, "{\"bone\": []}", "bad.bones.json", "bone: unknown field");
        assertBad(dir, "{\"bones\": [{\"name\": \"a\", \"a\": [0, 1], \"b\": [0, 1, 0], \"radius\": 0.1}]}",
                "bad.bones.json", "bones[0].a: needs 3 numbers");
        assertBad(dir, "{\"bones\": [{\"name\": \"a\", \"a\": [0, 1, 0], \"b\": [0, 1, 0], \"radius\": -0.1}]}",
                "bad.bones.json", "bones[0].radius: -0.1 m is outside");
        assertBad(dir, "{\"bones\": [{\"name\": \"a\", \"a\": [0, 1, 0], \"b\": [0, \"x\", 0], \"radius\": 0.1}]}",
                "bad.bones.json", "bones[0].b[1]: is not a finite number");
        assertBad(dir, "{\"bones\": [{\"name\": \"a\", \"a\": [0, 1, 0], \"b\": [0, 2, 0], \"radius\": 0.1},"
                + " {\"name\": \"a\", \"a\": [0, 1, 0], \"b\": [0, 2, 0], \"radius\": 0.1}]}", "bad.bones.json", "bones[1].name: 'a' appears twice");
        assertBad(dir, "{\"bones\": [{\"a\": [0, 1, 0], \"b\": [0, 2, 0], \"radius\": 0.1}]}", "bad.bones.json", "bones[0].name: missing");
        assertThatThrownBy(() -> BoneSet.load(dir.resolve("missing.bones.json")))
                .isInstanceOf(BadInputException.class).hasMessageEndingWith("missing.bones.json: no such file");
    }

    private static void assertBad(Path dir, String json, String where, String reason) throws IOException {
        Path f = dir.resolve("bad.bones.json");
        Files.writeString(f, json, StandardCharsets.UTF_8);
        assertThatThrownBy(() -> BoneSet.load(f)).isInstanceOf(BadInputException.class)
                .hasMessageContaining(where).hasMessageContaining(reason)
                .satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
    }

    @Test
    void pushesPointsOutOfCapsulesAndLeavesPinnedAndOutsidePointsAlone() {
        BoneSet bones = new BoneSet(List.of(new Bone("b", 0, 0, 0, 0, 1, 0, 0.1f)));
        float[] pos = {0.05f, 0.5f, 0, 0, 0.2f, 0, 0.3f, 0.5f, 0, 0.02f, 0.5f, 0.02f, 0, -0.05f, 0};
        boolean[] pinned = {false, false, false, true, false};
        int moved = bones.pushPointsOut(pos, 5, 0.01f, pinned);
        assertThat(moved).isEqualTo(3);
        assertThat(pos[0]).isEqualTo(0.11f, org.assertj.core.api.Assertions.within(1e-6f));
        assertThat(pos[1]).isEqualTo(0.5f);
        // a point on the axis goes out across it
        assertThat(bones.bones().get(0).distanceToAxis(pos[3], pos[4], pos[5])).isGreaterThanOrEqualTo(0.109f);
        assertThat(pos[6]).isEqualTo(0.3f);
        assertThat(pos[9]).isEqualTo(0.02f);
        // below the end: out of the end cap, along the axis
        assertThat(pos[13]).isLessThanOrEqualTo(-0.109f);
    }

    @Test
    void pushesEdgesThatPassThroughOut() {
        BoneSet bones = new BoneSet(List.of(new Bone("arm", 0, 0, 0, 1, 0, 0, 0.05f)));
        // edges across the capsule, through its axis and past it, and one well clear of it
        float[] pos = {0.5f, -0.1f, 0.02f, 0.5f, 0.1f, 0.02f, 0.3f, -0.1f, 0, 0.3f, 0.1f, 0, 0.5f, 0.5f, 0, 0.6f, 0.5f, 0};
        int[] edges = {0, 1, 2, 3, 4, 5};
        assertThat(bones.countEdgesThrough(pos, edges, 3)).isEqualTo(2);
        int moved = 0;
        for (int it = 0; it < 3; it++) moved += bones.pushEdgesOut(pos, edges, 3, 0.005f, null);
        assertThat(moved).isGreaterThanOrEqualTo(2);
        assertThat(bones.countEdgesThrough(pos, edges, 3)).isZero();
        assertThat(pos[12]).isEqualTo(0.5f);
        // a pinned end stays, the other moves
        float[] p2 = {0.5f, -0.1f, 0.01f, 0.5f, 0.1f, 0.01f};
        boolean[] pinned = {true, false};
        bones.pushEdgesOut(p2, new int[] {0, 1}, 1, 0.005f, pinned);
        assertThat(p2[0]).isEqualTo(0.5f);
        assertThat(p2[1]).isEqualTo(-0.1f);
        assertThat(p2[2]).isEqualTo(0.01f);
        assertThat(p2[5]).isGreaterThan(0.01f);
        assertThat(BoneSet.none().countEdgesThrough(pos, edges, 3)).isZero();
    }

    @Test
    void anEdgeIsPushedOnlyOutOfTheBonesItsMaskNames() {
        // two capsules: one along x at y = 0, one along x at y = 1
        BoneSet bones = new BoneSet(List.of(new Bone("low", 0, 0, 0, 1, 0, 0, 0.05f), new Bone("high", 0, 1, 0, 1, 1, 0, 0.05f)));
        // edge 0 crosses the low capsule, edge 1 the high one
        float[] start = {0.5f, -0.1f, 0.02f, 0.5f, 0.1f, 0.02f, 0.5f, 0.9f, 0.02f, 0.5f, 1.1f, 0.02f};
        int[] edges = {0, 1, 2, 3};
        float[] all = start.clone(), masked = start.clone(), wrong = start.clone();
        bones.pushEdgesOut(all, edges, 2, 0.005f, null);
        // the right bone per edge: the same push, bit for bit
        bones.pushEdgesOut(masked, edges, new int[] {0b01, 0b10}, 2, 0.005f, null);
        assertThat(masked).containsExactly(all);
        assertThat(bones.countEdgesThrough(masked, edges, 2)).isZero();
        // the other bone per edge: nothing moves; -1 tests every bone
        bones.pushEdgesOut(wrong, edges, new int[] {0b10, 0b01}, 2, 0.005f, null);
        assertThat(wrong).containsExactly(start);
        bones.pushEdgesOut(wrong, edges, new int[] {-1, -1}, 2, 0.005f, null);
        assertThat(wrong).containsExactly(all);
    }

    private static float dist(float ax, float ay, float az, float bx, float by, float bz) {
        return (float) Math.sqrt((ax - bx) * (ax - bx) + (ay - by) * (ay - by) + (az - bz) * (az - bz));
    }
}
