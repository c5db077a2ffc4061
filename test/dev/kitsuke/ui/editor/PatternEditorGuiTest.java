package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import com.formdev.flatlaf.FlatDarkLaf;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.Seam;
import dev.kitsuke.pattern.Stroke2D;
import dev.kitsuke.ui.Edt;
import java.awt.Dimension;
import java.awt.GraphicsEnvironment;
import java.awt.event.ActionEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.event.MouseEvent;
import java.awt.geom.Point2D;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.IntStream;
import javax.imageio.ImageIO;
import javax.swing.JFrame;
import javax.swing.JToggleButton;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;

/**
 * Drives the editor in a real window through a two-piece garment with synthetic mouse events on the
 * canvas and the editor's own key bindings: draw two pieces (one with a curve), sew them, flip one,
 * draw two strokes, show the mesh. Saves {@code target/editor.png}. Needs a display (xvfb-run, -Pgui).
 */
@Tag("gui")
class PatternEditorGuiTest {
    private static JFrame frame;
    private static PatternEditor editor;

    @BeforeAll
    static void open() throws Exception {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "no display");
        SwingUtilities.invokeAndWait(() -> {
            FlatDarkLaf.setup();
            editor = new PatternEditor(new Pattern(List.of()));
            frame = new JFrame("Pattern editor");
            frame.setContentPane(editor);
            frame.setSize(new Dimension(1000, 760));
            frame.setVisible(true);
            editor.canvas().fitView(new java.awt.geom.Rectangle2D.Double(-0.05, -0.05, 0.7, 0.5));
        });
    }

    @AfterAll
    static void close() throws Exception {
        if (frame != null) SwingUtilities.invokeAndWait(frame::dispose);
    }

    private static void mouse(int id, double x, double y, int clicks) throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            PatternCanvas c = editor.canvas();
            Point2D s = c.view().toScreen(x, y, new Point2D.Double());
            int mods = id == MouseEvent.MOUSE_MOVED || id == MouseEvent.MOUSE_RELEASED ? 0 : InputEvent.BUTTON1_DOWN_MASK;
            c.dispatchEvent(new MouseEvent(c, id, System.currentTimeMillis(), mods, (int) Math.round(s.getX()), (int) Math.round(s.getY()),
                    clicks, false, MouseEvent.BUTTON1));
        });
    }

    private static void click(double x, double y) throws Exception {
        mouse(MouseEvent.MOUSE_MOVED, x, y, 0);
        mouse(MouseEvent.MOUSE_PRESSED, x, y, 1);
        mouse(MouseEvent.MOUSE_RELEASED, x, y, 1);
    }

    private static void drag(double[][] path) throws Exception {
        mouse(MouseEvent.MOUSE_PRESSED, path[0][0], path[0][1], 1);
        for (int i = 1; i < path.length; i++) mouse(MouseEvent.MOUSE_DRAGGED, path[i][0], path[i][1], 1);
        mouse(MouseEvent.MOUSE_RELEASED, path[path.length - 1][0], path[path.length - 1][1], 1);
    }

    /** Runs what a key is bound to in the editor, as the key press would. */
    private static void key(int code, int modifiers) throws Exception {
        SwingUtilities.invokeAndWait(() -> {
            Object name = editor.getInputMap(javax.swing.JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT).get(KeyStroke.getKeyStroke(code, modifiers));
            assertThat(name).as("key %s bound", KeyEvent.getKeyText(code)).isNotNull();
            editor.getActionMap().get(name).actionPerformed(new ActionEvent(editor, ActionEvent.ACTION_PERFORMED, name.toString()));
        });
    }

    private static double[][] line(double x0, double y0, double x1, double y1, int n) {
        return IntStream.rangeClosed(0, n).mapToObj(i -> new double[] {x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n}).toArray(double[][]::new);
    }

    @Test
    void aTwoPieceGarmentDrawnSewnFlippedStrokedAndMeshed() throws Exception {
        // front: a 20 x 30 cm rectangle, closed by clicking its first point
        key(KeyEvent.VK_P, 0);
        assertThat(Edt.call(() -> editor.activeTool())).isInstanceOf(DrawPieceTool.class);
        for (double[] p : new double[][] {{0, 0}, {0.2, 0}, {0.2, 0.3}, {0, 0.3}}) click(p[0], p[1]);
        click(0, 0);
        // back: a rectangle whose top is a curve pulled by dragging, closed with Enter
        click(0.3, 0);
        click(0.5, 0);
        click(0.5, 0.3);
        drag(new double[][] {{0.4, 0.34}, {0.37, 0.34}, {0.34, 0.34}});
        click(0.3, 0.3);
        key(KeyEvent.VK_ENTER, 0);
        Pattern p = Edt.call(() -> editor.document().pattern());
        assertThat(p.pieces()).extracting(pc -> pc.outline().size()).containsExactly(4, 5);
        assertThat(p.pieces().get(1).outline().edges()).anySatisfy(e -> assertThat(e.isCubic()).isTrue());

        // sew the right side of the front to the left side of the back, bottom to bottom
        key(KeyEvent.VK_W, 0);
        click(0.2, 0.04);
        click(0.3, 0.04);
        p = Edt.call(() -> editor.document().pattern());
        assertThat(p.seams()).hasSize(1);
        Seam s = p.seams().get(0);
        assertThat(List.of(s.pieceA(), s.pieceB())).containsExactly(0, 1);
        assertThat(s.lengthA(p)).isEqualTo(s.lengthB(p));
        assertThat(s.reversed()).isTrue();

        // right-click the seam: its menu reverses it; Ctrl+Z turns it back
        SwingUtilities.invokeAndWait(() -> {
            PatternCanvas c = editor.canvas();
            Point2D sp = c.view().toScreen(0.3, 0.15, new Point2D.Double());
            c.dispatchEvent(new MouseEvent(c, MouseEvent.MOUSE_PRESSED, System.currentTimeMillis(), InputEvent.BUTTON3_DOWN_MASK,
                    (int) sp.getX(), (int) sp.getY(), 1, true, MouseEvent.BUTTON3));
        });
        javax.swing.JMenuItem reverse = Edt.call(() -> {
            for (java.awt.Window w : java.awt.Window.getWindows()) {
                for (javax.swing.JPopupMenu m : findAll(w, javax.swing.JPopupMenu.class)) {
                    for (java.awt.Component k : m.getComponents()) {
                        if (k instanceof javax.swing.JMenuItem i && "Reverse seam".equals(i.getText()) && m.isShowing()) return i;
                    }
                }
            }
            return null;
        });
        assertThat(reverse).as("seam menu shown").isNotNull();
        SwingUtilities.invokeAndWait(() -> {
            reverse.doClick();
            javax.swing.MenuSelectionManager.defaultManager().clearSelectedPath();
        });
        assertThat(Edt.call(() -> editor.document().pattern().seams().get(0).reversed())).isFalse();
        key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK);
        assertThat(Edt.call(() -> editor.document().pattern().seams().get(0).reversed())).isTrue();

        // select the back and flip it with F
        key(KeyEvent.VK_V, 0);
        click(0.4, 0.1);
        key(KeyEvent.VK_F, 0);
        assertThat(Edt.call(() -> editor.document().pattern().pieces().get(1).flipped())).isTrue();
        assertThat(Edt.call(() -> editor.statusMessage())).contains("back (inner) side");

        // strokes 1 and 2 across the two pieces
        key(KeyEvent.VK_K, 0);
        drag(line(0.03, 0.2, 0.17, 0.2, 8));
        drag(line(0.33, 0.2, 0.47, 0.2, 8));
        p = Edt.call(() -> editor.document().pattern());
        assertThat(p.strokes()).extracting(Stroke2D::order).containsExactly(1, 2);
        assertThat(p.strokes()).extracting(Stroke2D::piece).containsExactly(0, 1);

        // undo the second stroke, redo it
        key(KeyEvent.VK_Z, InputEvent.CTRL_DOWN_MASK);
        assertThat(Edt.call(() -> editor.document().pattern().strokes())).hasSize(1);
        key(KeyEvent.VK_Y, InputEvent.CTRL_DOWN_MASK);
        assertThat(Edt.call(() -> editor.document().pattern().strokes())).hasSize(2);

        // the wireframe, meshed in the background at 1 cm
        key(KeyEvent.VK_M, 0);
        PatternMesh mesh = null;
        for (int i = 0; i < 200 && mesh == null; i++) {
            Thread.sleep(50);
            mesh = Edt.call(() -> editor.meshOverlay().showsPattern(editor.document().pattern()) ? editor.meshOverlay().mesh() : null);
        }
        assertThat(mesh).as("mesh made").isNotNull();
        PatternMesh m = mesh;
        assertThat(m.pieceCount()).isEqualTo(2);
        assertThat(m.restArea(0)).isCloseTo(0.06, org.assertj.core.api.Assertions.within(1e-4));
        assertThat(m.triangleCount()).isGreaterThan(1000);
        assertThat(Edt.call(() -> editor.statusMessage())).startsWith("Mesh at 1.0 cm");

        // every tool button and command has a tooltip
        assertThat(Edt.call(() -> allTooltips(editor))).isTrue();

        key(KeyEvent.VK_A, 0);
        click(0.4, 0.1);
        save(Path.of("target/editor-points.png"));
        key(KeyEvent.VK_V, 0);
        click(0.1, 0.1);
        save(Path.of("target/editor.png"));
    }

    private static <T> List<T> findAll(java.awt.Container c, Class<T> type) {
        List<T> out = new java.util.ArrayList<>();
        if (type.isInstance(c)) out.add(type.cast(c));
        for (java.awt.Component k : c.getComponents()) if (k instanceof java.awt.Container sub) out.addAll(findAll(sub, type));
        return out;
    }

    private static boolean allTooltips(java.awt.Container c) {
        for (java.awt.Component k : c.getComponents()) {
            if (k instanceof javax.swing.AbstractButton b && (b.getToolTipText() == null || b.getToolTipText().isBlank())) return false;
            if (k instanceof javax.swing.JToolBar t) {
                for (java.awt.Component x : t.getComponents()) {
                    if (x instanceof JToggleButton || x instanceof javax.swing.JButton) {
                        if (((javax.swing.JComponent) x).getToolTipText() == null) return false;
                    }
                }
            }
            if (k instanceof java.awt.Container sub && !allTooltips(sub)) return false;
        }
        return true;
    }

    private static void save(Path out) throws Exception {
        BufferedImage img = Edt.call(() -> {
            BufferedImage b = new BufferedImage(frame.getContentPane().getWidth(), frame.getContentPane().getHeight(), BufferedImage.TYPE_INT_RGB);
            var g = b.createGraphics();
            frame.getContentPane().paint(g);
            g.dispose();
            return b;
        });
        Files.createDirectories(out.getParent());
        ImageIO.write(img, "png", out.toFile());
        assertThat(Files.size(out)).isGreaterThan(10_000);
    }
}
