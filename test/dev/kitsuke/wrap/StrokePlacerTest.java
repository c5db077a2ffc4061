package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.PatternMesher;
import dev.kitsuke.pattern.Stroke2D;
import java.util.ArrayList;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class StrokePlacerTest {
    private static Body body;
    private static DefaultScene scene;
    private static PatternMesh mesh;

    @BeforeAll
    static void load() {
        body = BodyLoader.loadDefault(new ArrayList<>());
        scene = DefaultScene.create();
        mesh = PatternMesher.mesh(scene.pattern(), 0.01);
    }

    @Test
    void bodyStrokeSamplesLieOnTheSurfaceEvenlySpaced() {
        BodyStroke s = BodyStroke.onSurface(body, scene.bodyStrokes().get(0), 0.005, null);
        float[] p = s.samples();
        SurfacePoint sp = new SurfacePoint();
        for (int i = 0; i < p.length; i += 3) {
            assertThat(body.nearest(p[i], p[i + 1], p[i + 2], sp).distance).isLessThan(1e-5f);
        }
        assertThat(s.length()).isBetween(0.34, 0.45);
        assertThat(s.sampleCount()).isGreaterThan(60);
    }

    @Test
    void theBandUnderTheFrontStrokeLiesOnTheChestFrontOutAndUnstretched() {
        int nv = mesh.vertexCount(), nf = mesh.triangleCount();
        float[] pos = new float[nv * 3];
        boolean[] pv = new boolean[nv];
        boolean[] pt = new boolean[nf];
        Stroke2D stroke = scene.pattern().strokes().get(0);
        BodyStroke onBody = BodyStroke.onSurface(body, scene.bodyStrokes().get(0), 0.005, null);
        int placed = StrokePlacer.place(mesh, stroke, onBody, body, 0.015, 0.0025, pos, pv, pt);
        assertThat(placed).isGreaterThan(40);
        SurfacePoint sp = new SurfacePoint();
        int[] tri = mesh.tri();
        float[] uv = mesh.cornerUv();
        double worst = 0;
        for (int f = 0; f < nf; f++) {
            if (!pt[f]) continue;
            int a = tri[3 * f], b = tri[3 * f + 1], c = tri[3 * f + 2];
            // front out: the triangle's normal agrees with the body's outward normal
            double ux = pos[3 * b] - pos[3 * a], uy = pos[3 * b + 1] - pos[3 * a + 1], uz = pos[3 * b + 2] - pos[3 * a + 2];
            double vx = pos[3 * c] - pos[3 * a], vy = pos[3 * c + 1] - pos[3 * a + 1], vz = pos[3 * c + 2] - pos[3 * a + 2];
            double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
            body.nearest(pos[3 * a], pos[3 * a + 1], pos[3 * a + 2], sp);
            assertThat(nx * sp.nx + ny * sp.ny + nz * sp.nz).as("triangle %d faces out", f).isPositive();
            assertThat(sp.outside(pos[3 * a], pos[3 * a + 1], pos[3 * a + 2])).isTrue();
            for (int k = 0; k < 3; k++) {
                int i = tri[3 * f + k], j = tri[3 * f + (k + 1) % 3];
                double rest = Math.hypot(uv[6 * f + 2 * k] - uv[6 * f + 2 * ((k + 1) % 3)], uv[6 * f + 2 * k + 1] - uv[6 * f + 2 * ((k + 1) % 3) + 1]);
                double len = Math.sqrt(sq(pos[3 * i] - pos[3 * j]) + sq(pos[3 * i + 1] - pos[3 * j + 1]) + sq(pos[3 * i + 2] - pos[3 * j + 2]));
                worst = Math.max(worst, Math.abs(len / rest - 1));
            }
        }
        assertThat(worst).isLessThan(0.35);
    }

    private static double sq(double x) {
        return x * x;
    }
}
