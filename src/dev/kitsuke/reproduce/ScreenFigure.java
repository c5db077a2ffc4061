package dev.kitsuke.reproduce;

import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.ui.editor.PatternEditor;
import dev.kitsuke.wrap.WrapResult;
import java.awt.Component;
import java.awt.Container;
import java.awt.Graphics2D;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.lang.reflect.InvocationTargetException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import javax.swing.SwingUtilities;

/**
 * Fig. 1: the two-pane screen, composed offscreen: the 3D view of the default body in its wrapped
 * T-shirt with the body strokes (left) and the pattern editor on the T-shirt's pattern, painted into
 * an image without a window (right).
 */
public final class ScreenFigure implements Figure {
    @Override
    public int[] numbers() {
        return new int[] {1};
    }

    @Override
    public String title() {
        return "The two-pane screen";
    }

    @Override
    public String claim() {
        return "Two windows side by side: the 3D character on the left, the 2D pattern editor on the right, where pieces "
                + "are drawn, flipped and sewn.";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        DefaultScene scene = DefaultScene.create();
        Pattern p = scene.pattern();
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("pieces", p.pieces().size());
        m.put("seams", p.seams().size());
        m.put("strokes", p.strokes().size());
        String finding = String.format(Locale.ROOT,
                "%sLeft, the 3D view: the default body in the wrapped T-shirt with its %d body strokes; right, the pattern editor "
                        + "with the T-shirt's %d pieces, %d seams and %d numbered strokes.",
                lab.draws() ? "" : "Not drawn (no pictures); the picture would show this. ", scene.bodyStrokes().size(),
                p.pieces().size(), p.seams().size(), p.strokes().size());
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            WrapResult r = lab.tshirt();
            BufferedImage left = lab.shot(r.model().tri, r.state().pos, null, StrokeMarks.overCloth(lab.body(), scene.bodyStrokes(), r.model().tri, r.state().pos),
                    ViewPreset.FRONT, Pictures.UPPER_BODY);
            BufferedImage right = editorImage(p, left.getWidth() * 5 / 4, left.getHeight());
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(List.of(left, right), List.of("3D view", "pattern editor"))));
        }
        // the claim is the picture: without one there is nothing to judge
        return new FigureReport(id(), title(), claim(), finding, lab.draws(), lab.draws(), m, pictures);
    }

    /**
     * The pattern editor on a pattern, laid out at a size and painted into an image (no window needed).
     *
     * @param p      the pattern
     * @param width  pixels
     * @param height pixels
     * @return the picture
     */
    static BufferedImage editorImage(Pattern p, int width, int height) throws IOException {
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        try {
            SwingUtilities.invokeAndWait(() -> {
                PatternEditor editor = new PatternEditor(p);
                editor.setSize(width, height);
                layout(editor);
                editor.fitToPattern();
                Graphics2D g = image.createGraphics();
                editor.printAll(g);
                g.dispose();
            });
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IOException("interrupted while painting the pattern editor", e);
        } catch (InvocationTargetException e) {
            throw new IOException("cannot paint the pattern editor: " + e.getCause(), e.getCause());
        }
        return image;
    }

    /** Lays out a component tree that has no window (validate() needs one). */
    private static void layout(Component c) {
        if (!(c instanceof Container k)) return;
        k.doLayout();
        for (Component child : k.getComponents()) layout(child);
    }
}
