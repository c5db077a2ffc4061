package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import java.lang.management.ManagementFactory;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/** The relaxation on solver threads gives the serial result bit for bit, on every body, and allocates nothing. */
class ParallelPhasesTest {
    private static SolverThreads two, three;

    @BeforeAll
    static void start() {
        two = new SolverThreads(2);
        three = new SolverThreads(3);
    }

    @AfterAll
    static void stop() {
        two.close();
        three.close();
    }

    static Stream<Path> bodies() {
        return ClothTestBodies.files();
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void aTubeOnTheBodyWithBonesPinsAndAnActivePartRelaxesAsOnOneThread(Path file) {
        Body body = ClothTestBodies.body(file);
        // the starting circle cuts into the trunk: collision, un-flipping and sharp folds all take part
        GridCloth g = ClothTestBodies.torsoTube(body, 60, 12);
        ClothModel m = g.model();
        BoneSet bones = BoneSet.fit(body);
        boolean[] activeTri = new boolean[m.triangleCount()], activeVertex = new boolean[m.vertexCount];
        for (int f = 0; f < m.triangleCount(); f++) activeTri[f] = f % 7 != 3;
        for (int v = 0; v < m.vertexCount; v++) activeVertex[v] = v % 11 != 5;
        ClothState serial = relaxed(m, body, bones, g.pos(), null, activeTri, activeVertex);
        for (SolverThreads team : new SolverThreads[] {two, three}) {
            ClothState parallel = relaxed(m, body, bones, g.pos(), team, activeTri, activeVertex);
            assertThat(parallel.pos).as("%d threads", team.count()).containsExactly(serial.pos);
            assertThat(parallel.closest).containsExactly(serial.closest);
            assertThat(parallel.contact).containsExactly(serial.contact);
        }
    }

    @Test
    void aSheetInFreeSpaceRelaxesAsOnOneThread() {
        GridCloth g = GridCloth.sheet(37, 23, 0.01f, 0, 1, 0);
        float[] start = RelaxerFreeTest.stretched(g.pos(), 1.2f, 0.9f);
        ClothState serial = ClothState.of(g.model(), start), parallel = ClothState.of(g.model(), start);
        new Relaxer(g.model(), null, null, RelaxParams.defaults()).relax(serial, 80);
        new Relaxer(g.model(), null, null, RelaxParams.defaults(), three).relax(parallel, 80);
        assertThat(parallel.pos).containsExactly(serial.pos);
    }

    @Test
    void anIterationOnThreadsAllocatesNothing() {
        Body body = ClothTestBodies.body(ClothTestBodies.files().findFirst().orElseThrow());
        GridCloth g = ClothTestBodies.torsoTube(body, 60, 12);
        ClothState s = ClothState.of(g.model(), g.pos());
        Relaxer r = new Relaxer(g.model(), body, BoneSet.fit(body), RelaxParams.defaults(), two);
        r.relax(s, 2000);
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long id = Thread.currentThread().getId();
        long before = mx.getThreadAllocatedBytes(id);
        r.relax(s, 300);
        long after = mx.getThreadAllocatedBytes(id);
        assertThat(after - before).isLessThan(1024);
    }

    @Test
    void aPartsFailureReachesTheCallerAndAClosedTeamRunsOnTheCaller() {
        SolverThreads team = new SolverThreads(2);
        int[] ran = new int[4];
        team.run(4, k -> ran[k]++);
        assertThat(ran).containsExactly(1, 1, 1, 1);
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> team.run(3, k -> {
            if (k == 2) throw new IllegalStateException("part 2");
        })).hasMessage("part 2");
        team.close();
        Thread[] ranOn = new Thread[3];
        team.run(3, k -> ranOn[k] = Thread.currentThread());
        assertThat(ranOn).containsOnly(Thread.currentThread());
    }

    /** 25 iterations with pins on every 13th vertex, 20 with only part of the cloth active, then a settle. */
    private static ClothState relaxed(ClothModel m, Body body, BoneSet bones, float[] start, SolverThreads team, boolean[] activeTri,
                                      boolean[] activeVertex) {
        ClothState s = ClothState.of(m, start);
        for (int v = 0; v < m.vertexCount; v += 13) s.pinned[v] = true;
        Relaxer r = new Relaxer(m, body, bones, RelaxParams.defaults(), team);
        r.relax(s, 25);
        r.setActive(activeTri, activeVertex);
        r.relax(s, 20);
        r.setActive(null, null);
        r.settle(s, 0.05f, 20);
        return s;
    }
}
