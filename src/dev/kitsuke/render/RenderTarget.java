package dev.kitsuke.render;

import static org.lwjgl.opengl.GL33C.*;

import java.awt.image.BufferedImage;
import java.awt.image.DataBufferInt;
import java.nio.IntBuffer;
import org.lwjgl.system.MemoryUtil;

/**
 * Where frames are drawn: a multisampled framebuffer (colour + depth), resolved into a plain one
 * and read back as BGRA / {@code UNSIGNED_INT_8_8_8_8_REV}, which is exactly the int layout of a
 * {@link BufferedImage#TYPE_INT_ARGB} image. Buffers grow and shrink with the requested size.
 * GL thread only.
 */
final class RenderTarget implements AutoCloseable {
    private final int samples;
    private final int drawFbo = glGenFramebuffers();
    private final int resolveFbo = glGenFramebuffers();
    private final int colorMs = glGenRenderbuffers();
    private final int depthMs = glGenRenderbuffers();
    private final int colorResolved = glGenRenderbuffers();
    private int width;
    private int height;
    private IntBuffer pixels;

    RenderTarget() {
        samples = Math.min(4, glGetInteger(GL_MAX_SAMPLES));
    }

    /**
     * Binds the drawing framebuffer at the given size (reallocating when it changed).
     *
     * @param w pixels, at least 1
     * @param h pixels, at least 1
     */
    void bind(int w, int h) {
        if (w != width || h != height) allocate(w, h);
        glBindFramebuffer(GL_FRAMEBUFFER, drawFbo);
        glViewport(0, 0, w, h);
    }

    private void allocate(int w, int h) {
        glBindRenderbuffer(GL_RENDERBUFFER, colorMs);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
        glBindRenderbuffer(GL_RENDERBUFFER, depthMs);
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
        glBindRenderbuffer(GL_RENDERBUFFER, colorResolved);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glBindFramebuffer(GL_FRAMEBUFFER, drawFbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorMs);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthMs);
        check("draw");
        glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colorResolved);
        check("resolve");
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        if (pixels != null) MemoryUtil.memFree(pixels);
        pixels = MemoryUtil.memAllocInt(w * h);
        width = w;
        height = h;
    }

    private static void check(String which) {
        int status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            throw new IllegalStateException(which + " framebuffer incomplete: 0x" + Integer.toHexString(status));
        }
    }

    /**
     * Resolves the samples and copies the frame into an image of the same size, top row first.
     *
     * @param dest a {@code TYPE_INT_ARGB} (or {@code TYPE_INT_RGB}) image of the bound size
     * @return dest
     */
    BufferedImage readInto(BufferedImage dest) {
        readInto(((DataBufferInt) dest.getRaster().getDataBuffer()).getData());
        return dest;
    }

    /**
     * Resolves the samples and copies the frame into packed ARGB ints, top row first.
     *
     * @param argb at least width*height ints
     * @return argb
     */
    int[] readInto(int[] argb) {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo);
        glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo);
        glPixelStorei(GL_PACK_ALIGNMENT, 4);
        glReadPixels(0, 0, width, height, GL_BGRA, GL_UNSIGNED_INT_8_8_8_8_REV, pixels);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        // GL rows run bottom-up, image rows top-down
        for (int y = 0; y < height; y++) pixels.get((height - 1 - y) * width, argb, y * width, width);
        return argb;
    }

    @Override
    public void close() {
        glDeleteFramebuffers(new int[] {drawFbo, resolveFbo});
        glDeleteRenderbuffers(new int[] {colorMs, depthMs, colorResolved});
        if (pixels != null) MemoryUtil.memFree(pixels);
    }
}
