package dev.kitsuke.pattern;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class EdgeTest {
    /** Quarter circle of radius 1 as the usual cubic (k = 0.5523). */
    private static Edge quarter() {
        double k = 0.5522847498;
        return Edge.cubic(1, 0, 1, k, k, 1, 0, 1);
    }

    @Test
    void lineLengthAndPoint() {
        Edge e = Edge.line(0, 0, 3, 4);
        assertThat(e.length()).isEqualTo(5.0);
        double[] p = e.point(0.5, new double[2]);
        assertThat(p).containsExactly(1.5, 2.0);
        assertThat(e.parameterAt(0.3)).isEqualTo(0.3);
    }

    @Test
    void cubicQuarterCircleLength() {
        assertThat(quarter().length()).isCloseTo(Math.PI / 2, within(1e-3));
    }

    @Test
    void parameterAtInvertsArcLength() {
        Edge e = Edge.cubic(0, 0, 0.5, 0, 1, 1, 1, 2);
        Edge[] half = e.split(e.parameterAt(0.25));
        assertThat(half[0].length()).isCloseTo(0.25 * e.length(), within(1e-9));
        assertThat(half[1].length()).isCloseTo(0.75 * e.length(), within(1e-9));
    }

    @Test
    void areaTermIsExactForCubics() {
        // quarter disc closed by two radii: area is the quarter circle's, up to the cubic's tiny error
        Outline o = new Outline(java.util.List.of(Edge.line(0, 0, 1, 0), quarter(), Edge.line(0, 1, 0, 0)));
        assertThat(o.signedArea()).isCloseTo(Math.PI / 4, within(5e-4));
        // and equals a fine polygon's area much more closely
        double[] xy = o.densify(1e-4, 16);
        double a = 0;
        for (int i = 0, n = xy.length / 2; i < n; i++) {
            int j = (i + 1) % n;
            a += 0.5 * (xy[2 * i] * xy[2 * j + 1] - xy[2 * j] * xy[2 * i + 1]);
        }
        assertThat(o.signedArea()).isCloseTo(a, within(1e-7));
    }

    @Test
    void quadraticRaisesExactly() {
        Edge q = Edge.quadratic(0, 0, 1, 2, 2, 0);
        double[] p = q.point(0.5, new double[2]);
        // quadratic at 1/2: 0.25 P0 + 0.5 Q + 0.25 P2 = (1, 1)
        assertThat(p[0]).isCloseTo(1.0, within(1e-12));
        assertThat(p[1]).isCloseTo(1.0, within(1e-12));
    }

    @Test
    void reversedAndTransformed() {
        Edge e = Edge.cubic(0, 0, 1, 0, 2, 1, 2, 2);
        Edge r = e.reversed();
        assertThat(r.point(0.3, new double[2])).containsExactly(e.point(0.7, new double[2]));
        Edge t = e.transformed(new double[] {2, 0, 1, 0, 2, -1});
        assertThat(t.length()).isCloseTo(2 * e.length(), within(1e-9));
        assertThat(t.x0()).isEqualTo(1.0);
        assertThat(t.y0()).isEqualTo(-1.0);
    }
}
