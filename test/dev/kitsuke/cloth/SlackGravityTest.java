package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Locale;
import org.junit.jupiter.api.Test;

/**
 * {@link RelaxParams#slackGravity}: cloth hanging from what holds it settles near its rest length instead
 * of sagging on, while loose cloth falls as it does with ordinary gravity.
 */
class SlackGravityTest {
    private static final int NU = 20, NV = 30;
    private static final float SPACING = 0.01f, TOP = 1.5f;

    /** How a sheet hangs: from its top row, from its two top corners, or not at all. */
    private enum Hold { TOP_ROW, TOP_CORNERS, NOTHING }

    /** The mean height of the sheet's vertices (and of its bottom row) after each of the given iteration counts. */
    private static double[][] after(boolean slack, Hold hold, int... iterations) {
        GridCloth g = GridCloth.sheet(NU, NV, SPACING, 0, TOP - (NV - 1) * SPACING, 0);
        ClothState s = ClothState.of(g.model(), g.pos());
        int top = (NV - 1) * NU;
        if (hold == Hold.TOP_ROW) for (int i = 0; i < NU; i++) s.pinned[top + i] = true;
        if (hold == Hold.TOP_CORNERS) s.pinned[top] = s.pinned[top + NU - 1] = true;
        Relaxer r = new Relaxer(g.model(), null, null, RelaxParams.defaults().withSlackGravity(slack));
        double[][] out = new double[iterations.length][2];
        int done = 0;
        for (int k = 0; k < iterations.length; k++) {
            r.relax(s, iterations[k] - done);
            done = iterations[k];
            double all = 0, bottom = 0;
            for (int v = 0; v < NU * NV; v++) all += s.pos[3 * v + 1];
            for (int i = 0; i < NU; i++) bottom += s.pos[3 * i + 1];
            out[k][0] = all / (NU * NV);
            out[k][1] = bottom / NU;
        }
        return out;
    }

    @Test
    void aSheetHangingFromItsTopRowSettlesWhereOrdinaryGravityStretchesItOn() {
        double rest = TOP - (NV - 1) * SPACING;
        double[][] plain = after(false, Hold.TOP_ROW, 200, 400), slack = after(true, Hold.TOP_ROW, 200, 400);
        System.out.printf(Locale.ROOT, "bottom row below its rest height after 200 and 400 iterations: plain %.2f / %.2f mm, slack %.2f / %.2f mm%n",
                1000 * (rest - plain[0][1]), 1000 * (rest - plain[1][1]), 1000 * (rest - slack[0][1]), 1000 * (rest - slack[1][1]));
        // ordinary gravity: the sheet hangs stretched and still sinking
        assertThat(rest - plain[1][1]).isGreaterThan(0.02);
        assertThat(plain[0][1] - plain[1][1]).isGreaterThan(0.005);
        // slack gravity: the edges carry it at about 1 % of stretch (about 3 mm over its 29 cm), and it stays
        assertThat(rest - slack[1][1]).isBetween(0.0, 0.006);
        assertThat(Math.abs(slack[0][1] - slack[1][1])).isLessThan(0.001);
    }

    @Test
    void looseClothFallsAsWithOrdinaryGravityAndClothHeldAtItsWidthDoesNotSag() {
        double start = TOP - 0.5 * (NV - 1) * SPACING;
        double plain = start - after(false, Hold.NOTHING, 200)[0][0], slack = start - after(true, Hold.NOTHING, 200)[0][0];
        double plainHung = start - after(false, Hold.TOP_CORNERS, 200)[0][0], slackHung = start - after(true, Hold.TOP_CORNERS, 200)[0][0];
        System.out.printf(Locale.ROOT, "mean drop in 200 iterations: free plain %.2f slack %.2f mm; hung by two corners plain %.2f slack %.2f mm%n",
                1000 * plain, 1000 * slack, 1000 * plainHung, 1000 * slackHung);
        // 200 steps of 0.1 mm: a sheet held by nothing falls the whole way either way
        assertThat(plain).isCloseTo(0.02, org.assertj.core.api.Assertions.within(0.0005));
        assertThat(slack).isCloseTo(plain, org.assertj.core.api.Assertions.within(0.0005));
        // held by its two top corners, as wide apart as the sheet, it cannot drape without stretching its top
        // edge: ordinary gravity stretches it into a sag, slack gravity lets it settle until the edges carry it
        assertThat(slackHung).isBetween(0.002, 0.5 * plainHung);
    }
}
