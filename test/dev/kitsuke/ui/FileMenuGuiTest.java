package dev.kitsuke.ui;

import static org.assertj.core.api.Assertions.assertThat;

import de.javagl.jgltf.model.AccessorModel;
import de.javagl.jgltf.model.GltfModel;
import de.javagl.jgltf.model.MeshModel;
import de.javagl.jgltf.model.io.GltfModelReader;
import dev.kitsuke.export.ImageSize;
import dev.kitsuke.mesh.ObjFile;
import dev.kitsuke.mesh.ObjWriter;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.pattern.io.PatternFiles;
import dev.kitsuke.render.Palette;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import javax.swing.SwingWorker;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.MethodOrderer;
import org.junit.jupiter.api.Order;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestMethodOrder;
import org.junit.jupiter.api.io.TempDir;

/**
 * The File menu in the window (needs a display): the default T-shirt wrapped, then exported in every format
 * and read back; then another body opened, onto which the garment moves.
 */
@Tag("gui")
@TestMethodOrder(MethodOrderer.OrderAnnotation.class)
class FileMenuGuiTest {
    private static MainFrame frame;

    @TempDir
    Path dir;

    @BeforeAll
    static void open() throws Exception {
        frame = GuiFrames.openDefaultScene();
    }

    @AfterAll
    static void close() throws Exception {
        GuiFrames.close(frame);
    }

    /** File &gt; Export &gt; Garment OBJ, as it shows when the menu opens (event thread). */
    private static javax.swing.JMenuItem garmentObjItem() {
        javax.swing.JMenu file = frame.getJMenuBar().getMenu(0);
        for (java.awt.Component c : file.getMenuComponents()) {
            if (c instanceof javax.swing.JMenu m && m.getText().equals("Export")) {
                m.setSelected(false);
                m.setSelected(true);
                m.setSelected(false);
                return m.getItem(0);
            }
        }
        throw new AssertionError("no File > Export");
    }

    private static String done(SwingWorker<String, Void> w) throws Exception {
        assertThat(w).isNotNull();
        return w.get();
    }

    @Test
    @Order(1)
    void exportsTheWrappedGarmentInEveryFormat() throws Exception {
        assertThat(Edt.call(() -> frame.exports().exportObj(dir.resolve("early.obj")))).as("no garment before a wrap").isNull();
        assertThat(Files.exists(dir.resolve("early.obj"))).isFalse();
        assertThat(Edt.call(() -> garmentObjItem().isEnabled())).as("Garment OBJ without a garment").isFalse();
        assertThat(Edt.call(() -> garmentObjItem().getToolTipText())).contains("Wrap first");

        // 3 cm cloth edges: a quick wrap
        Edt.call(() -> {
            frame.editor().meshOverlay().setEdgeLength(0.03, frame.editor().document().pattern());
            return frame.dressing().wrap();
        });
        for (int i = 0; i < 1800 && Edt.call(() -> frame.dressing().wrapping()); i++) Thread.sleep(100);
        assertThat(Edt.call(() -> frame.dressing().scene().garment())).as("wrapped").isNotNull();
        Garment g = Edt.call(() -> frame.dressing().scene().garment());

        assertThat(Edt.call(() -> garmentObjItem().isEnabled())).as("Garment OBJ with a garment").isTrue();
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

    @Test
    @Order(2)
    void openingAnotherBodyMovesTheGarmentOntoIt() throws Exception {
        Garment before = Edt.call(() -> frame.dressing().scene().garment());
        assertThat(before).as("the garment of the first test").isNotNull();
        Path tall = dir.resolve("tall.obj");
        ObjWriter.write(frame.body().mesh().scaled(1.1f), tall, new String[0], null);
        dev.kitsuke.body.Body first = frame.body();
        Edt.call(() -> frame.openBody(tall)).get();
        // done() runs on the event thread after get() returns
        for (int i = 0; i < 100 && Edt.call(() -> frame.dressing().scene().body()) == first; i++) Thread.sleep(100);
        DressingPane.Scene now = Edt.call(() -> frame.dressing().scene());
        assertThat(now.body()).isSameAs(frame.body());
        assertThat(now.garment()).isNotNull().isNotSameAs(before);
        float top0 = maxY(before.positions()), top1 = maxY(now.garment().positions());
        assertThat(top1 / top0).isBetween(1.07f, 1.13f);
        assertThat(now.garment().quality().nanVertices()).isZero();
        // the body strokes come along too, so the next Wrap pairs them with the pattern's
        assertThat(now.strokes().count(dev.kitsuke.wrap.SurfaceStroke.Surface.BODY)).isEqualTo(4);
        // and a body the user opens is told about (its inner shells)
        assertThat(Edt.call(() -> frame.status().message())).startsWith("Opened " + tall + "; the garment and the 4 body strokes moved onto it (")
                .contains("there are 3 closed shells, 2 partly inside it and 1 just outside it");
        // one step undoes the open: the old body and its garment again
        Edt.call(() -> {
            frame.history().undoStep();
            return null;
        });
        assertThat(Edt.call(() -> frame.dressing().scene().garment())).isSameAs(before);
    }

    private static float maxY(float[] pos) {
        float m = -Float.MAX_VALUE;
        for (int i = 1; i < pos.length; i += 3) m = Math.max(m, pos[i]);
        return m;
    }
}
