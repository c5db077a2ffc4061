package dev.kitsuke.render;

import static org.lwjgl.egl.EGL10.*;
import static org.lwjgl.egl.EGL12.EGL_RENDERABLE_TYPE;
import static org.lwjgl.egl.EGL14.EGL_OPENGL_API;
import static org.lwjgl.egl.EGL14.EGL_OPENGL_BIT;
import static org.lwjgl.egl.EGL14.eglBindAPI;
import static org.lwjgl.egl.EGL15.*;

import org.lwjgl.PointerBuffer;
import org.lwjgl.egl.EGL;
import org.lwjgl.egl.EGLCapabilities;
import org.lwjgl.opengl.GL;
import org.lwjgl.system.JNI;
import org.lwjgl.system.MemoryStack;

/**
 * A GL context on EGL's surfaceless platform (Mesa): no display and no window, drawing only into
 * framebuffer objects. It needs {@code EGL_MESA_platform_surfaceless} and
 * {@code EGL_KHR_surfaceless_context}.
 */
final class EglContext extends GlContext {
    /** {@code EGL_PLATFORM_SURFACELESS_MESA} (LWJGL has no constant for it). */
    private static final int EGL_PLATFORM_SURFACELESS_MESA = 0x31DD;

    /** EGL's library and its surfaceless display are the process's: the last context to close frees them (guarded by the lock). */
    private static final Object EGL_LOCK = new Object();
    private static int users;

    private final long display;
    private final long context;

    private EglContext(long display, long context) {
        this.display = display;
        this.context = context;
    }

    /** @return a surfaceless EGL context, current on the calling thread */
    static EglContext surfaceless() throws GlUnavailableException {
        synchronized (EGL_LOCK) {
            if (users == 0) EGL.create();
            users++;
        }
        long display = 0;
        try {
            EGLCapabilities client = EGL.getCapabilities();
            // LWJGL 3.4.3 reads EGL_EXT_platform_base as false although Mesa has it: look at the
            // function itself, and call it directly since its binding rejects a null native display
            long getPlatformDisplay = client.eglGetPlatformDisplayEXT;
            if (getPlatformDisplay == 0) throw new GlUnavailableException("no eglGetPlatformDisplayEXT");
            display = JNI.callPPP(EGL_PLATFORM_SURFACELESS_MESA, 0L, 0L, getPlatformDisplay);
            if (display == EGL_NO_DISPLAY) throw new GlUnavailableException("no surfaceless display (error 0x" + Integer.toHexString(eglGetError()) + ")");
            long context;
            try (MemoryStack stack = MemoryStack.stackPush()) {
                if (!eglInitialize(display, stack.mallocInt(1), stack.mallocInt(1))) {
                    throw new GlUnavailableException("eglInitialize failed (error 0x" + Integer.toHexString(eglGetError()) + ")");
                }
                if (!EGL.createDisplayCapabilities(display).EGL_KHR_surfaceless_context) {
                    throw new GlUnavailableException("no EGL_KHR_surfaceless_context");
                }
                if (!eglBindAPI(EGL_OPENGL_API)) throw new GlUnavailableException("no desktop OpenGL API");
                PointerBuffer configs = stack.mallocPointer(1);
                var count = stack.mallocInt(1);
                int[] configAttribs = {
                    EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_NONE};
                if (!eglChooseConfig(display, stack.ints(configAttribs), configs, count) || count.get(0) == 0) {
                    throw new GlUnavailableException("no RGB8/depth24 OpenGL config");
                }
                int[] contextAttribs = {
                    EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                    EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
                context = eglCreateContext(display, configs.get(0), EGL_NO_CONTEXT, stack.ints(contextAttribs));
                if (context == EGL_NO_CONTEXT) throw new GlUnavailableException("no 3.3 core context (error 0x" + Integer.toHexString(eglGetError()) + ")");
            }
            if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
                eglDestroyContext(display, context);
                throw new GlUnavailableException("eglMakeCurrent failed (error 0x" + Integer.toHexString(eglGetError()) + ")");
            }
            try {
                loadFunctions(name -> org.lwjgl.egl.EGL10.eglGetProcAddress(name));
            } catch (GlUnavailableException | RuntimeException e) {
                eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
                eglDestroyContext(display, context);
                throw e;
            }
            return new EglContext(display, context);
        } catch (GlUnavailableException | RuntimeException e) {
            release(display);
            throw e;
        }
    }

    @Override
    public void close() {
        releaseFunctions();
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        release(display);
    }

    private static void release(long display) {
        synchronized (EGL_LOCK) {
            if (--users > 0) return;
            if (display != EGL_NO_DISPLAY) eglTerminate(display);
            EGL.destroy();
        }
    }
}
