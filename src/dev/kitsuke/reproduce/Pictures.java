package dev.kitsuke.reproduce;

import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.GlUnavailableException;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.render.PngCapture;
import dev.kitsuke.render.Renderer;
import dev.kitsuke.render.ViewPreset;
import java.awt.Color;
import java.awt.Font;
import java.awt.Graphics2D;
import java.awt.RenderingHints;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;

/**
 * Offscreen pictures of the figures (EGL or OSMesa without a display) and the composites made of
 * them, written as PNGs into one folder.
 */
public final class Pictures implements AutoCloseable {
    /** Height of a caption strip under a panel, pixels. */
    private static final int CAPTION = 22;
    /** The upper body with the arms, the T-shirt's frame: min xyz, max xyz (metres). */
    public static final float[] UPPER_BODY = {-0.45f, 0.85f, -0.25f, 0.45f, 1.65f, 0.25f};
    /** Chest to knees, the skirt's frame (as large as {@link #UPPER_BODY}, so both show at one scale). */
    public static final float[] LOWER_BODY = {-0.45f, 0.55f, -0.25f, 0.45f, 1.35f, 0.25f};

    private final Renderer renderer;
    private final Path dir;
    private final int width;
    private final int height;

    private Pictures(Renderer renderer, Path dir, int width, int height) {
        this.renderer = renderer;
        this.dir = dir;
        this.width = width;
        this.height = height;
    }

    /**
     * @param dir    the folder the pictures go into (it must exist)
     * @param width  panel width, pixels
     * @param height panel height, pixels
     * @return the pictures
     * @throws GlUnavailableException when there is no OpenGL
     */
    public static Pictures open(Path dir, int width, int height) throws GlUnavailableException {
        return new Pictures(Renderer.open(), dir, width, height);
    }

    /** @return panel width, pixels */
    public int width() {
        return width;
    }

    /** @return panel height, pixels */
    public int height() {
        return height;
    }

    /**
     * One view of a body, optionally with a cloth, its triangle colours, bones and marks.
     *
     * @param body    the body
     * @param tri     #F*3 cloth triangles, or null for none
     * @param pos     #V*3 cloth positions
     * @param triRgb  #F colours {@code 0xRRGGBB}, or null for the front/back colours
     * @param bones   bones to show inside the body, or null
     * @param marks   strokes and pins, or null
     * @param view    where from
     * @param frame   the box to frame: min xyz, max xyz
     * @return the picture
     */
    public BufferedImage view(TriMesh body, int[] tri, float[] pos, int[] triRgb, BoneSet bones, Overlay marks,
                              ViewPreset view, float[] frame) {
        renderer.setBody(body);
        if (tri == null) {
            renderer.clearCloth();
        } else {
            renderer.setCloth(tri, pos);
            renderer.setClothTriangleColors(triRgb);
        }
        renderer.setBones(bones == null ? null : capsules(bones));
        renderer.setOverlay(marks == null ? Overlay.EMPTY : marks);
        Camera camera = new Camera();
        camera.frame(frame);
        camera.preset(view);
        return renderer.renderImage(camera, width, height);
    }

    /** @param on draw mesh edges in the next views */
    public void setWireframe(boolean on) {
        renderer.setWireframe(on);
    }

    /**
     * Writes a picture.
     *
     * @param name  file name, {@code fig8-along.png}
     * @param image the picture
     * @return the file name
     * @throws IOException when it cannot be written
     */
    public String write(String name, BufferedImage image) throws IOException {
        PngCapture.write(image, dir.resolve(name));
        return name;
    }

    /**
     * Panels side by side, each with its caption below.
     *
     * @param panels   pictures of one height
     * @param captions one per panel
     * @return the composite
     */
    public static BufferedImage row(List<BufferedImage> panels, List<String> captions) {
        int w = 0, h = 0;
        for (BufferedImage p : panels) {
            w += p.getWidth();
            h = Math.max(h, p.getHeight());
        }
        BufferedImage out = new BufferedImage(w, h + CAPTION, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = out.createGraphics();
        g.setRenderingHint(RenderingHints.KEY_TEXT_ANTIALIASING, RenderingHints.VALUE_TEXT_ANTIALIAS_ON);
        g.setColor(Color.WHITE);
        g.fillRect(0, 0, w, h + CAPTION);
        g.setFont(new Font(Font.SANS_SERIF, Font.PLAIN, 13));
        int x = 0;
        for (int i = 0; i < panels.size(); i++) {
            BufferedImage p = panels.get(i);
            g.drawImage(p, x, 0, null);
            g.setColor(Color.DARK_GRAY);
            g.drawString(captions.get(i), x + 6, h + CAPTION - 7);
            x += p.getWidth();
        }
        g.dispose();
        return out;
    }

    /** #B*7 capsules (ax, ay, az, bx, by, bz, radius) of a bone set. */
    private static float[] capsules(BoneSet bones) {
        List<Bone> b = bones.bones();
        float[] c = new float[7 * b.size()];
        for (int i = 0; i < b.size(); i++) {
            Bone x = b.get(i);
            float[] one = {x.ax(), x.ay(), x.az(), x.bx(), x.by(), x.bz(), x.radius()};
            System.arraycopy(one, 0, c, 7 * i, 7);
        }
        return c;
    }

    @Override
    public void close() {
        renderer.close();
    }
}
