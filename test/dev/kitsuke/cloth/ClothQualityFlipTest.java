package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.SurfacePoint;
import java.util.ArrayList;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

/**
 * The flip count in a gap between body parts: a sleeve's underside beside the trunk faces the trunk and
 * is right side out; cloth facing into the chest is inside out, bones or not.
 */
class ClothQualityFlipTest {
    private static Body body;
    private static BoneSet bones;

    @BeforeAll
    static void load() {
        body = BodyLoader.loadDefault(new ArrayList<>());
        bones = BoneSet.fit(body);
    }

    @Test
    void aSleevesUndersideBesideTheTrunkIsNotFlipped() {
        // between the right upper arm and the trunk, 2.5 cm from the trunk's side (as a relaxed sleeve hangs)
        float x = -0.165f, y = 1.182f, z = 0.006f;
        Bone arm = bones.bones().stream().filter(b -> b.name().equals("upperarm.R")).findFirst().orElseThrow();
        double[] out = arm.fromAxis(x, y, z, new double[3]);
        SurfacePoint sp = body.nearest(x, y, z, new SurfacePoint());
        // the nearest body point is on the trunk, whose normal points back toward the arm
        assertThat(out[0] * sp.nx + out[1] * sp.ny + out[2] * sp.nz).isNegative();
        ClothModel m = oneTriangle();
        float[] pos = corners(x, y, z, out);
        assertThat(ClothQuality.measure(m, pos, body, null).flippedTriangles()).as("the body test alone").isEqualTo(1);
        assertThat(ClothQuality.measure(m, pos, body, bones).flippedTriangles()).as("with the arm's bone").isZero();
    }

    @Test
    void clothFacingIntoTheChestIsFlippedWithBonesToo() {
        float x = 0, y = 1.20f, z = 0.145f;
        SurfacePoint sp = body.nearest(x, y, z, new SurfacePoint());
        double[] in = {-sp.nx, -sp.ny, -sp.nz};
        ClothModel m = oneTriangle();
        float[] pos = corners(x, y, z, in);
        assertThat(ClothQuality.measure(m, pos, body, bones).flippedTriangles()).isEqualTo(1);
    }

    /** One counter-clockwise rest triangle of 1 cm. */
    private static ClothModel oneTriangle() {
        return ClothModel.builder().triangles(new int[] {0, 1, 2}).restCorners(new float[] {0, 0, 0.01f, 0, 0, 0.01f}).vertexCount(3).build();
    }

    /** A 1 cm triangle about (x, y, z) whose front normal (corners 0, 1, 2 counter-clockwise) points along n. */
    private static float[] corners(float x, float y, float z, double[] n) {
        double l = Math.sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        double nx = n[0] / l, ny = n[1] / l, nz = n[2] / l;
        // u: any unit vector across n; v = n x u, so that u x v = n
        double ux = Math.abs(nx) < 0.9 ? 0 : -nz, uy = Math.abs(nx) < 0.9 ? -nz : 0, uz = Math.abs(nx) < 0.9 ? ny : nx;
        double ul = Math.sqrt(ux * ux + uy * uy + uz * uz);
        ux /= ul;
        uy /= ul;
        uz /= ul;
        double vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
        float s = 0.01f;
        return new float[] {x, y, z, (float) (x + s * ux), (float) (y + s * uy), (float) (z + s * uz),
            (float) (x + s * vx), (float) (y + s * vy), (float) (z + s * vz)};
    }
}
