package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Locale;
import org.junit.jupiter.api.Test;

/** {@link RelaxParams#slackGravity}: a hanging cloth settles at its rest length instead of sagging on. */
class SlackGravityTest {
    private static final int NU = 20, NV = 30;
    private static final float SPACING = 0.01f, TOP = 1.5f;

    /** The mean height of the bottom row after each of the given iteration counts, the top row pinned. */
    private static double[] bottomAfter(boolean slack, int... iterations) {
        GridCloth g = GridCloth.sheet(NU, NV, SPACING, 0, TOP - (NV - 1) * SPACING, 0);
        ClothState s = ClothState.of(g.model(), g.pos());
        for (int i = 0; i < NU; i++) s.pinned[(NV - 1) * NU + i] = true;
        Relaxer r = new Relaxer(g.model(), null, null, RelaxParams.defaults().withSlackGravity(slack));
        double[] out = new double[iterations.length];
        int done = 0;
        for (int k = 0; k < iterations.length; k++) {
            r.relax(s, iterations[k] - done);
            done = iterations[k];
            double y = 0;
            for (int i = 0; i < NU; i++) y += s.pos[3 * i + 1];
            out[k] = y / NU;
        }
        return out;
    }

    @Test
    void aHangingSheetStopsSaggingAtItsRestLengthWhereOrdinaryGravityStretchesItOn() {
        double rest = TOP - (NV - 1) * SPACING;
        double[] plain = bottomAfter(false, 200, 400), slack = bottomAfter(true, 200, 400);
        System.out.printf(Locale.ROOT, "bottom row below its rest height after 200 and 400 iterations: plain %.2f / %.2f mm, slack %.2f / %.2f mm%n",
                1000 * (rest - plain[0]), 1000 * (rest - plain[1]), 1000 * (rest - slack[0]), 1000 * (rest - slack[1]));
        // ordinary gravity: the sheet hangs stretched and still sinking
        assertThat(rest - plain[1]).isGreaterThan(0.005);
        assertThat(plain[0] - plain[1]).isGreaterThan(0.0005);
        // slack gravity: at most a little past its rest length, and still
        assertThat(rest - slack[1]).isBetween(-0.001, 0.002);
        assertThat(Math.abs(slack[0] - slack[1])).isLessThan(0.0002);
    }
}
