package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import de.javagl.jgltf.model.AccessorModel;
import de.javagl.jgltf.model.GltfModel;
import de.javagl.jgltf.model.MeshModel;
import de.javagl.jgltf.model.io.GltfModelReader;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.export.ImageSize;
import dev.kitsuke.mesh.ObjFile;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.io.PatternFiles;
import dev.kitsuke.render.Palette;
import java.awt.GraphicsEnvironment;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** File &gt; Export in the window: the default T-shirt wrapped, then written in every format and read back (needs a display). */
@Tag("gui")
class ExportGuiTest {
    private static MainFrame frame;

    @TempDir
    Path dir;

    @BeforeAll
    static void open() throws Exception {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "no display");
        java.util.List<String> warnings = new java.util.ArrayList<>();
        DefaultScene scene = DefaultScene.create();
        frame = MainFrame.launch(BodyLoader.loadDefault(warnings), "default character", scene.pattern(), scene.bodyStrokes(), warnings);
        Assumptions.assumeTrue(frame.view3d().unavailableReason() == null, () -> "no GL: " + frame.view3d().unavailableReason());
    }

    @AfterAll
    static void close() throws Exception {
        if (frame != null) SwingUtilities.invokeAndWait(frame::dispose);
    }

    private static String done(SwingWorker<String, Void> w) throws Exception {
        assertThat(w).isNotNull();
        String line = w.get();
        // done() has run on the event thread once this returns
        SwingUtilities.invokeAndWait(() -> { });
        return line;
    }

    @Test
    void exportsTheWrappedGarmentInEveryFormat() throws Exception {
        assertThat(Edt.call(() -> frame.exports().exportObj(dir.resolve("early.obj")))).as("no garment before a wrap").isNull();
        assertThat(Files.exists(dir.resolve("early.obj"))).isFalse();

        Edt.call(() -> frame.dressing().wrap());
        for (int i = 0; i < 1800 && Edt.call(() -> frame.dressing().wrapping()); i++) Thread.sleep(100);
        assertThat(Edt.call(() -> frame.dressing().scene().garment())).as("wrapped").isNotNull();
        Garment g = Edt.call(() -> frame.dressing().scene().garment());

        assertThat(done(Edt.call(() -> frame.exports().exportObj(dir.resolve("shirt.obj"))))).contains("shirt.mtl");
        ObjFile obj = ObjReader.read(dir.resolve("shirt.obj"));
        assertThat(obj.mesh().vertexCount()).isEqualTo(g.model().vertexCount);
        assertThat(obj.cornerUv()).containsExactly(g.mesh().cornerUv());
        assertThat(obj.groups()).hasSize(4);

        done(Edt.call(() -> frame.exports().exportGlb(dir.resolve("scene.glb"))));
        GltfModel glb = new GltfModelReader().read(dir.resolve("scene.glb"));
        assertThat(glb.getMeshModels()).extracting(MeshModel::getName).containsExactly("body", "garment");
        AccessorModel pos = glb.getMeshModels().get(1).getMeshPrimitiveModels().get(0).getAttributes().get("POSITION");
        // the T-shirt's seams: one glTF vertex per piece on each seam vertex
        assertThat(pos.getCount()).isGreaterThan(g.model().vertexCount);

        done(Edt.call(() -> frame.exports().exportSvg(dir.resolve("shirt.svg"))));
        assertThat(PatternFiles.read(dir.resolve("shirt.svg")).pieces()).hasSize(4);

        done(Edt.call(() -> frame.exports().exportPng(dir.resolve("view.png"), new ImageSize(320, 480))));
        BufferedImage png = ImageIO.read(dir.resolve("view.png").toFile());
        assertThat(png.getWidth()).isEqualTo(320);
        assertThat(png.getHeight()).isEqualTo(480);
        int shown = 0;
        for (int y = 0; y < png.getHeight(); y++) for (int x = 0; x < png.getWidth(); x++) if ((png.getRGB(x, y) & 0xFFFFFF) != Palette.BACKGROUND_3D) shown++;
        assertThat(shown).isGreaterThan(320 * 480 / 20);
    }
}
