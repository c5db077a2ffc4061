package dev.kitsuke.render;

import dev.kitsuke.mesh.TriMesh;
import java.awt.image.BufferedImage;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.CompletionException;

/**
 * The 3D renderer: one offscreen GL context on its own thread, the scene on the GPU (body, cloth
 * with a front and a back colour, overlay marks), and frames read back into images.
 * <p>
 * Setters may be called from any thread; they record the latest value and the next frame uploads
 * it, so many changes between two frames cost one upload. Cloth positions that change every frame
 * ({@link #setClothPositions}) upload positions and normals only, never the triangles.
 */
public final class Renderer implements AutoCloseable {
    private final GlThread gl;
    private final Scene scene;
    private final Object lock = new Object();

    private TriMesh body;
    private boolean bodyDirty;
    private int[] clothTri;
    private int clothVertexCount;
    private boolean clothTriDirty;
    private float[] clothPos = new float[0];
    private float[] clothPosUpload = new float[0];
    private boolean clothPosDirty;
    private int[] triangleColors;
    private boolean triangleColorsDirty;
    private Overlay overlay = Overlay.EMPTY;
    private boolean overlayDirty;
    private boolean wireframe;
    private float[] bones;
    private boolean bonesDirty;

    private Renderer(GlThread gl, Scene scene) {
        this.gl = gl;
        this.scene = scene;
    }

    /**
     * Opens a GL context (hidden GLFW window, EGL surfaceless or OSMesa) and its renderer.
     *
     * @return the renderer
     * @throws GlUnavailableException when this machine has no usable OpenGL 3.3
     */
    public static Renderer open() throws GlUnavailableException {
        GlThread gl = GlThread.start();
        try {
            return new Renderer(gl, gl.submit(Scene::new).join());
        } catch (CompletionException e) {
            gl.close();
            throw new GlUnavailableException(e.getCause().getMessage());
        }
    }

    /** @return the GL renderer, version and kind of context */
    public String description() {
        return gl.description();
    }

    /**
     * Sets the character's body.
     *
     * @param mesh the body, metres; null for none. Read, not copied: do not change it afterwards.
     */
    public void setBody(TriMesh mesh) {
        synchronized (lock) {
            body = mesh;
            bodyDirty = true;
        }
    }

    /**
     * Sets the cloth: its triangles and first positions. The front side of a triangle is the side
     * from which its corners run counter-clockwise. Per-triangle colours set before are dropped.
     *
     * @param tri #F*3 indices into pos (copied)
     * @param pos #V*3 packed xyz, metres (copied)
     * @throws IllegalArgumentException when an index is out of range or a length is not a multiple of 3
     */
    public void setCloth(int[] tri, float[] pos) {
        if (tri.length % 3 != 0 || pos.length % 3 != 0) throw new IllegalArgumentException("tri and pos lengths must be multiples of 3");
        int nv = pos.length / 3;
        for (int i : tri) if (i < 0 || i >= nv) throw new IllegalArgumentException("cloth index " + i + " out of range 0.." + (nv - 1));
        synchronized (lock) {
            clothTri = tri.clone();
            clothVertexCount = nv;
            clothTriDirty = true;
            triangleColors = null;
            triangleColorsDirty = true;
            copyClothPositions(pos);
        }
    }

    /**
     * Moves the cloth's vertices (the triangles stay). Copies the array now, so the caller may go on
     * changing its own.
     *
     * @param pos #V*3 packed xyz, the same #V as given to {@link #setCloth}
     * @throws IllegalArgumentException when the length does not match or there is no cloth
     */
    public void setClothPositions(float[] pos) {
        synchronized (lock) {
            if (clothTri == null || pos.length != 3 * clothVertexCount) {
                throw new IllegalArgumentException("cloth has " + clothVertexCount + " vertices, got " + pos.length + " floats");
            }
            copyClothPositions(pos);
        }
    }

    private void copyClothPositions(float[] pos) {
        if (clothPos.length != pos.length) clothPos = new float[pos.length];
        System.arraycopy(pos, 0, clothPos, 0, pos.length);
        clothPosDirty = true;
    }

    /** Removes the cloth. */
    public void clearCloth() {
        synchronized (lock) {
            clothTri = null;
            clothVertexCount = 0;
            clothTriDirty = true;
            clothPosDirty = false;
        }
    }

    /**
     * Colours each cloth triangle on both sides (a strain map, say) instead of the front and back colours.
     *
     * @param rgb #F colours {@code 0xRRGGBB} (copied), or null to go back to front and back colours
     * @throws IllegalArgumentException when there is no cloth or the length is not its #F
     */
    public void setClothTriangleColors(int[] rgb) {
        synchronized (lock) {
            if (rgb != null && (clothTri == null || rgb.length != clothTri.length / 3)) {
                throw new IllegalArgumentException("need one colour per cloth triangle");
            }
            triangleColors = rgb == null ? null : rgb.clone();
            triangleColorsDirty = true;
        }
    }

    /**
     * Shows bones: capsules drawn over the body, translucent (they lie inside it).
     *
     * @param capsules #B*7: ax, ay, az, bx, by, bz, radius per bone, metres (copied); null hides them
     * @throws IllegalArgumentException when the length is not a multiple of 7 or a value is not finite
     */
    public void setBones(float[] capsules) {
        if (capsules != null) {
            if (capsules.length % 7 != 0) throw new IllegalArgumentException("need 7 floats per bone, got " + capsules.length);
            for (float f : capsules) if (!Float.isFinite(f)) throw new IllegalArgumentException("bone value is not finite");
        }
        synchronized (lock) {
            bones = capsules == null ? null : capsules.clone();
            bonesDirty = true;
        }
    }

    /** @param on whether to draw the edges of the body and the cloth over them */
    public void setWireframe(boolean on) {
        synchronized (lock) {
            wireframe = on;
        }
    }

    /** @param marks lines and points to draw over the scene ({@link Overlay#EMPTY} for none) */
    public void setOverlay(Overlay marks) {
        synchronized (lock) {
            overlay = marks;
            overlayDirty = true;
        }
    }

    /**
     * Draws a frame on the GL thread.
     *
     * @param camera the camera; it is {@link Camera#update updated} to the image's size now, and must
     *               not change until the frame is done
     * @param dest   a {@code TYPE_INT_ARGB} image to fill; must not be touched until the frame is done
     * @return completes with dest when the frame is in it
     */
    public CompletableFuture<BufferedImage> render(Camera camera, BufferedImage dest) {
        camera.update(dest.getWidth(), dest.getHeight());
        return gl.submit(() -> {
            sync();
            return scene.draw(camera, dest);
        });
    }

    /**
     * Draws a frame into packed ints and waits for it (for code that has no use for images, such as
     * benchmarks and pixel checks).
     *
     * @param camera the camera
     * @param width  pixels
     * @param height pixels
     * @param argb   at least width*height ints; receives {@code 0xAARRGGBB}, top row first
     * @return argb
     */
    public int[] renderArgb(Camera camera, int width, int height, int[] argb) {
        if (argb.length < width * height) throw new IllegalArgumentException("need " + width * height + " ints, got " + argb.length);
        camera.update(width, height);
        return gl.submit(() -> {
            sync();
            return scene.draw(camera, width, height, argb);
        }).join();
    }

    /**
     * Draws a frame into a new image and waits for it (for PNG capture).
     *
     * @param camera the camera
     * @param width  pixels
     * @param height pixels
     * @return the frame
     */
    public BufferedImage renderImage(Camera camera, int width, int height) {
        return render(camera, new BufferedImage(width, height, BufferedImage.TYPE_INT_ARGB)).join();
    }

    /** Hands the scene changes recorded since the last frame to the GPU (GL thread). */
    private void sync() {
        TriMesh newBody = null;
        int[] newTri = null, newColors = null;
        Overlay newOverlay = null;
        float[] newBones = null;
        boolean b, t, p, c, wire, bn;
        synchronized (lock) {
            b = bodyDirty;
            t = clothTriDirty;
            p = clothPosDirty && clothTri != null;
            c = triangleColorsDirty;
            if (b) newBody = body;
            if (t) newTri = clothTri;
            if (p) {
                // swap buffers so that setters can fill one while the other is uploaded
                float[] swap = clothPosUpload;
                clothPosUpload = clothPos;
                clothPos = swap;
            }
            if (c) newColors = triangleColors;
            if (overlayDirty) newOverlay = overlay;
            wire = wireframe;
            bn = bonesDirty;
            if (bn) newBones = bones;
            bonesDirty = false;
            bodyDirty = clothTriDirty = clothPosDirty = triangleColorsDirty = overlayDirty = false;
        }
        if (b) scene.setBody(newBody);
        if (t) scene.setClothTriangles(newTri);
        if (p) scene.setClothPositions(clothPosUpload);
        if (c) scene.setTriangleColors(newColors);
        if (newOverlay != null) scene.setOverlay(newOverlay);
        if (bn) scene.setBones(newBones);
        scene.setWireframe(wire);
    }

    /** Frees the GPU resources and the context, after the frames already asked for; later frames fail. */
    @Override
    public void close() {
        gl.run(scene::close);
        gl.close();
    }
}
