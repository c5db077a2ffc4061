package dev.kitsuke.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.awt.image.BufferedImage;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code kitsuke render}, run in-process as the command line would. */
class RenderCommandTest {
    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        return Main.run(args, new PrintWriter(out, true), new PrintWriter(err, true));
    }

    @Test
    void aMalformedObjExitsWithStatus2AndOneLineNamingFileAndLine(@TempDir Path dir) throws Exception {
        Path bad = dir.resolve("bad.obj");
        Files.writeString(bad, "# a triangle\nv 0 0 0\nv 1 0 0\nv 0 1 nan\nf 1 2 3\n");
        Path png = dir.resolve("out.png");
        int status = run("render", "--body", bad.toString(), "--out", png.toString());
        assertThat(status).isEqualTo(2);
        assertThat(err.toString().strip()).isEqualTo(bad + ":4: coordinate is nan (not finite)");
        assertThat(err.toString().strip().lines()).hasSize(1);
        assertThat(png).doesNotExist();
    }

    @Test
    void aBodyNoPersonsSizeInTheUnitsGivenIsRefusedAsAScenarioRefusesIt(@TempDir Path dir) {
        String body = "models/makehuman-default-apose.obj";
        Path png = dir.resolve("x.png");
        assertThat(run("render", "--body", body, "--out", png.toString(), "--units", "cm")).isEqualTo(2);
        assertThat(err.toString()).isEqualTo("--units: the body is 0.0163 m tall read in cm: no person is under 0.3 m or over 3.0 m"
                + " (is " + body + " in other units?)\n");
        assertThat(png).doesNotExist();
    }

    @Test
    void badArgumentsExitWithStatus2(@TempDir Path dir) {
        assertThat(run("render", "--body", "models/makehuman-default-apose.obj", "--out", dir.resolve("x.png").toString(), "--view", "top"))
                .isEqualTo(2);
        assertThat(err.toString()).contains("front, back or side");
        assertThat(run("render", "--body", dir.resolve("missing.obj").toString(), "--out", dir.resolve("x.png").toString())).isEqualTo(2);
        assertThat(err.toString()).endsWith(dir.resolve("missing.obj") + ": no such file\n");
    }

    @Test
    void aMistypedKindOfGlContextIsBadInputNotAMachineWithoutOpenGl(@TempDir Path dir) {
        String was = System.getProperty("kitsuke.gl");
        System.setProperty("kitsuke.gl", "bogus");
        try {
            Path png = dir.resolve("x.png");
            assertThat(run("render", "--body", "models/makehuman-default-apose.obj", "--out", png.toString())).isEqualTo(2);
            assertThat(err.toString()).isEqualTo("-Dkitsuke.gl=bogus: unknown kind of OpenGL context (glfw, egl, osmesa, or none for none)\n");
            assertThat(png).doesNotExist();
        } finally {
            if (was == null) System.clearProperty("kitsuke.gl");
            else System.setProperty("kitsuke.gl", was);
        }
    }

    @Test
    void anOutThatIsAFolderNotAPngOrUnwritableIsRefusedBeforeDrawing(@TempDir Path dir) throws Exception {
        String body = "models/makehuman-default-apose.obj";
        assertThat(run("render", "--body", body, "--out", dir.toString())).isEqualTo(2);
        assertThat(err.toString()).isEqualTo("--out: '" + dir + "' is a folder, not a file\n");
        err.getBuffer().setLength(0);
        assertThat(run("render", "--body", body, "--out", dir.resolve("hm4.jpg").toString())).isEqualTo(2);
        assertThat(err.toString()).isEqualTo("--out: '" + dir.resolve("hm4.jpg") + "' is not a .png file name\n");
        Path file = Files.writeString(dir.resolve("x.txt"), "a file");
        err.getBuffer().setLength(0);
        assertThat(run("render", "--body", body, "--out", file.resolve("x.png").toString())).isEqualTo(2);
        assertThat(err.toString()).isEqualTo("--out: '" + file + "' is not a folder\n");
        assertThat(out.toString()).isEmpty();
        try (var s = Files.list(dir)) {
            assertThat(s).containsExactly(file);
        }
    }

    @Test
    void anOutWhereNoFileCanBeMadeIsAUsersMistake() {
        // /proc takes no new files, even from root
        Assumptions.assumeTrue(Files.isDirectory(Path.of("/proc/self")), "no /proc");
        assertThat(run("render", "--body", "models/makehuman-default-apose.obj", "--out", "/proc/x.png")).isEqualTo(2);
        assertThat(err.toString()).isEqualTo("/proc/x.png: cannot write (no new file can be made in /proc)\n");
    }

    @Test
    void rendersTheDefaultBodyToAPng(@TempDir Path dir) throws Exception {
        Path png = dir.resolve("side.png");
        int status = run("render", "--body", "models/makehuman-default-apose.obj", "--out", png.toString(),
                "--view", "side", "--width", "200", "--height", "240");
        Assumptions.assumeTrue(status != RenderCommand.EXIT_NO_GL, "no OpenGL");
        assertThat(status).as(err.toString()).isZero();
        BufferedImage img = ImageIO.read(png.toFile());
        assertThat(img.getWidth()).isEqualTo(200);
        assertThat(img.getHeight()).isEqualTo(240);
        int body = 0;
        for (int y = 0; y < 240; y++) for (int x = 0; x < 200; x++) if ((img.getRGB(x, y) & 0xFFFFFF) != dev.kitsuke.render.Palette.BACKGROUND_3D) body++;
        assertThat(body).isGreaterThan(200 * 240 / 25);
        assertThat(img.getRGB(2, 2) & 0xFFFFFF).isEqualTo(dev.kitsuke.render.Palette.BACKGROUND_3D);
    }
}
