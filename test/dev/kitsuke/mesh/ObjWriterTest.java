package dev.kitsuke.mesh;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Writing OBJ: what is read back is bit for bit what was written. */
class ObjWriterTest {
    private static TriMesh randomMesh(boolean uv) {
        Random r = new Random(42);
        int nv = 500;
        float[] pos = new float[nv * 3];
        for (int i = 0; i < pos.length; i++) {
            // awkward floats: tiny, huge, negative zero, subnormal, long mantissas
            switch (i % 7) {
                case 0 -> pos[i] = Float.MIN_VALUE * (1 + r.nextInt(100));
                case 1 -> pos[i] = -0f;
                case 2 -> pos[i] = (float) (r.nextGaussian() * 1e30);
                case 3 -> pos[i] = Math.nextUp(1f / 3f);
                default -> pos[i] = r.nextFloat() * 2 - 1;
            }
        }
        int[] tri = new int[900 * 3];
        // every vertex on some triangle (uv travel through faces), the rest random
        for (int i = 0; i < tri.length; i++) tri[i] = i < nv ? i : r.nextInt(nv);
        float[] tex = null;
        if (uv) {
            tex = new float[nv * 2];
            for (int i = 0; i < tex.length; i++) tex[i] = r.nextFloat();
        }
        return new TriMesh(pos, tri, tex);
    }

    @Test
    void writeThenReadIsBitExact(@TempDir Path dir) throws Exception {
        for (boolean uv : new boolean[] {false, true}) {
            TriMesh m = randomMesh(uv);
            Path f = dir.resolve("m" + uv + ".obj");
            ObjWriter.write(m, f, new String[] {"test mesh", "second line"}, uv ? new String[] {"m.mtl", "cloth"} : null);
            ObjFile back = ObjReader.read(f);
            assertThat(back.mesh().tri).containsExactly(m.tri);
            assertThat(back.mesh().pos.length).isEqualTo(m.pos.length);
            assertThat(bits(back.mesh().pos)).containsExactly(bits(m.pos));
            if (uv) {
                assertThat(bits(back.mesh().uv)).containsExactly(bits(m.uv));
            } else {
                assertThat(back.mesh().uv).isNull();
            }
            String text = Files.readString(f);
            assertThat(text).startsWith("# test mesh\n# second line\n");
            assertThat(text.contains("usemtl cloth")).isEqualTo(uv);
        }
    }

    private static int[] bits(float[] f) {
        int[] b = new int[f.length];
        for (int i = 0; i < f.length; i++) b[i] = Float.floatToRawIntBits(f[i]);
        return b;
    }

    @Test
    void writesAtomicallyLeavingNoTemporaryFiles(@TempDir Path dir) throws Exception {
        Path f = dir.resolve("out.obj");
        ObjWriter.write(randomMesh(false), f, new String[0], null);
        ObjWriter.write(randomMesh(true), f, new String[0], null);
        try (Stream<Path> s = Files.list(dir)) {
            assertThat(s.map(p -> p.getFileName().toString())).containsExactly("out.obj");
        }
        assertThat(ObjReader.read(f).mesh().uv).isNotNull();
    }
}
