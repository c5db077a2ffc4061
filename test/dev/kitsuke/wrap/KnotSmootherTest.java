package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.GridCloth;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.cloth.Relaxer;
import org.junit.jupiter.api.Test;

class KnotSmootherTest {
    private static final int N = 17;
    private static final float SPACING = 0.01f;
    private static final int ITERATIONS = 5;

    /** A flat sheet with its middle crumpled: pulled toward the centre and its vertices pushed alternately out and in. */
    private static ClothState knotted(ClothModel model, float[] flat) {
        float[] p = flat.clone();
        float c = (N - 1) * SPACING / 2;
        for (int j = 0; j < N; j++) {
            for (int i = 0; i < N; i++) {
                int v = j * N + i;
                float dx = p[3 * v] - c, dy = p[3 * v + 1] - c;
                if (dx * dx + dy * dy > 0.025f * 0.025f) continue;
                p[3 * v] = c + 0.3f * dx;
                p[3 * v + 1] = c + 0.3f * dy;
                p[3 * v + 2] = ((i + j) % 2 == 0 ? 1 : -1) * 0.006f + (i % 3 - 1) * 0.004f;
            }
        }
        return ClothState.of(model, p);
    }

    private static double maxStrain(ClothModel m, float[] p) {
        double max = 0;
        for (int e = 0; e < m.edgeCount(); e++) {
            int a = m.edges[2 * e], b = m.edges[2 * e + 1];
            double dx = p[3 * a] - p[3 * b], dy = p[3 * a + 1] - p[3 * b + 1], dz = p[3 * a + 2] - p[3 * b + 2];
            max = Math.max(max, Math.abs(Math.sqrt(dx * dx + dy * dy + dz * dz) / m.restLength[e] - 1));
        }
        return max;
    }

    @Test
    void aKnotIsSmoothedOutAndTheRestOfTheSheetStays() {
        GridCloth sheet = GridCloth.sheet(N, N, SPACING, 0, 0, 0);
        ClothModel m = sheet.model();
        ClothState s = knotted(m, sheet.pos());
        assertThat(maxStrain(m, s.pos)).isGreaterThan(0.5);
        int left = KnotSmoother.smooth(m, s, null, new Relaxer(m, null, null, RelaxParams.defaults().withGravityStep(0)), 0.0025f, 3, 3, 50, ITERATIONS);
        assertThat(left).isZero();
        assertThat(maxStrain(m, s.pos)).isLessThanOrEqualTo(KnotSmoother.KNOT_STRAIN);
        // smoothed flat: the knot's middle back near the sheet's plane
        int mid = (N / 2) * N + N / 2;
        assertThat(Math.abs(s.pos[3 * mid + 2])).isLessThan(0.003f);
        // the corners, far from the knot, are where they were
        for (int v : new int[] {0, N - 1, N * (N - 1), N * N - 1}) {
            for (int k = 0; k < 3; k++) assertThat(Math.abs(s.pos[3 * v + k] - sheet.pos()[3 * v + k])).isLessThan(1e-3f);
        }
    }

    @Test
    void aHealthyClothIsLeftBitForBit() {
        GridCloth sheet = GridCloth.sheet(N, N, SPACING, 0, 0, 0);
        ClothState s = ClothState.of(sheet.model(), sheet.pos());
        assertThat(KnotSmoother.smooth(sheet.model(), s, null, new Relaxer(sheet.model(), null, null, RelaxParams.defaults()), 0.0025f, 3, 3, 50, 50)).isZero();
        assertThat(s.pos).containsExactly(sheet.pos());
    }

    @Test
    void smoothingIsDeterministic() {
        GridCloth sheet = GridCloth.sheet(N, N, SPACING, 0, 0, 0);
        RelaxParams params = RelaxParams.defaults().withGravityStep(0);
        ClothState a = knotted(sheet.model(), sheet.pos()), b = knotted(sheet.model(), sheet.pos());
        KnotSmoother.smooth(sheet.model(), a, null, new Relaxer(sheet.model(), null, null, params), 0.0025f, 3, 1, 50, 20);
        KnotSmoother.smooth(sheet.model(), b, null, new Relaxer(sheet.model(), null, null, params), 0.0025f, 3, 1, 50, 20);
        assertThat(a.pos).containsExactly(b.pos);
    }
}
