package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import java.nio.file.Path;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * {@link Relaxer#settle}: the strain limit run to convergence takes every edge back within the bound,
 * holds the pins, keeps the cloth outside the body, and leaves cloth already within the bound alone.
 */
class SettleTest {
    private static final float LIMIT = 0.08f;
    /**
     * How far past the bound a settled edge may lie: the last pass finds every edge within rounding of it,
     * and the edges after it in that pass may move its ends a little.
     */
    private static final double ROUNDING = 1e-3;

    static Stream<Path> bodies() {
        return ClothTestBodies.files();
    }

    /** A 20 x 15 sheet of 1 cm edges with its interior vertices jumbled by up to 0.6 edge lengths (a knot all over). */
    private static ClothState jumbled(GridCloth g, long seed) {
        ClothState s = ClothState.of(g.model(), g.pos());
        Random r = new Random(seed);
        for (int i = 0; i < s.pos.length; i++) s.pos[i] += (float) (0.006 * (2 * r.nextDouble() - 1));
        return s;
    }

    private static double worstStrain(ClothModel m, float[] p) {
        return ClothQuality.measure(m, p, null, null).edgeStrainMax();
    }

    @Test
    void aJumbledSheetSettlesWithinTheBoundAndItsPinsStay() {
        GridCloth g = GridCloth.sheet(20, 15, 0.01f, 0, 1, 0);
        ClothState s = jumbled(g, 7);
        s.pinned[0] = s.pinned[19] = true;
        float[] pins = {s.pos[0], s.pos[1], s.pos[2], s.pos[57], s.pos[58], s.pos[59]};
        assertThat(worstStrain(g.model(), s.pos)).isGreaterThan(0.5);
        int left = new Relaxer(g.model(), null, null, RelaxParams.defaults()).settle(s, LIMIT, 1000);
        assertThat(left).isZero();
        assertThat(worstStrain(g.model(), s.pos)).isLessThanOrEqualTo(LIMIT + ROUNDING);
        assertThat(new float[] {s.pos[0], s.pos[1], s.pos[2], s.pos[57], s.pos[58], s.pos[59]}).containsExactly(pins);
    }

    @Test
    void clothWithinTheBoundIsLeftAsItWasAndTooFewPassesSayWhatIsLeft() {
        GridCloth g = GridCloth.sheet(20, 15, 0.01f, 0, 1, 0);
        ClothState s = ClothState.of(g.model(), g.pos());
        Relaxer r = new Relaxer(g.model(), null, null, RelaxParams.defaults());
        assertThat(r.settle(s, LIMIT, 100)).isZero();
        assertThat(s.pos).containsExactly(g.pos());
        ClothState knot = jumbled(g, 11);
        int strained = r.settle(knot.copy(), LIMIT, 1);
        assertThat(strained).isGreaterThan(0);
        assertThat(r.settle(knot, LIMIT, 1000)).isZero();
    }

    @Test
    void settlingIsBitIdenticalFromRunToRun() {
        GridCloth g = GridCloth.sheet(20, 15, 0.01f, 0, 1, 0);
        ClothState a = jumbled(g, 3), b = jumbled(g, 3);
        new Relaxer(g.model(), null, null, RelaxParams.defaults()).settle(a, LIMIT, 200);
        new Relaxer(g.model(), null, null, RelaxParams.defaults()).settle(b, LIMIT, 200);
        assertThat(a.pos).containsExactly(b.pos);
    }

    @ParameterizedTest
    @MethodSource("bodies")
    void aKnottedTubeOnTheBodySettlesOutsideIt(Path file) {
        Body body = ClothTestBodies.body(file);
        GridCloth g = ClothTestBodies.torsoTube(body, 100, 20);
        ClothState s = ClothState.of(g.model(), g.pos());
        Relaxer r = new Relaxer(g.model(), body, BoneSet.none(), RelaxParams.defaults());
        r.relax(s, 100);
        // a knot: a patch of the tube crumpled in on itself
        Random rnd = new Random(5);
        for (int v = 40; v < 60; v++) {
            for (int row = 8; row < 12; row++) {
                int i = 3 * (row * 100 + v);
                for (int k = 0; k < 3; k++) s.pos[i + k] += (float) (0.01 * (2 * rnd.nextDouble() - 1));
            }
        }
        ClothQuality before = ClothQuality.measure(g.model(), s.pos, body, null);
        assertThat(before.edgeStrainMax()).isGreaterThan(0.3);
        r.settle(s, LIMIT, 200);
        ClothQuality q = ClothQuality.measure(g.model(), s.pos, body, null);
        assertThat(q.nanVertices()).isZero();
        assertThat(q.penetratingVertices()).isZero();
        assertThat(q.edgeStrainMax()).isLessThan(0.10);
    }
}
