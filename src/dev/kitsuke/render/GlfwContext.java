package dev.kitsuke.render;

import static org.lwjgl.glfw.GLFW.*;

import org.lwjgl.glfw.GLFWErrorCallback;
import org.lwjgl.opengl.GL;
import org.lwjgl.system.Platform;

/**
 * A GL context made by GLFW: a hidden 16x16 window on the X display, or an OSMesa (software)
 * context on GLFW's null platform when there is no display. Drawing goes to framebuffer objects,
 * never to the window.
 */
final class GlfwContext extends GlContext {
    /**
     * GLFW's state is the process's, not a context's: initialising, terminating and making windows go
     * through this lock, and GLFW is terminated only when its last context closes (the 3D view and an
     * export or a test's renderer may each hold one, on their own threads).
     */
    private static final Object GLFW_LOCK = new Object();
    /** Contexts open now (guarded by GLFW_LOCK). */
    private static int users;
    /** The platform GLFW was initialised for while {@link #users} is above 0 (guarded by GLFW_LOCK). */
    private static int initialisedPlatform;

    private final long window;

    private GlfwContext(long window) {
        this.window = window;
    }

    /** @return a context in a hidden window on the current X display */
    static GlfwContext hiddenWindow() throws GlUnavailableException {
        // on Linux the display is X11 (DISPLAY is set); asking for any platform would probe Wayland too
        return open(Platform.get() == Platform.LINUX ? GLFW_PLATFORM_X11 : GLFW_ANY_PLATFORM, GLFW_NATIVE_CONTEXT_API);
    }

    /** @return an OSMesa software context on GLFW's null platform (no display needed) */
    static GlfwContext osMesa() throws GlUnavailableException {
        return open(GLFW_PLATFORM_NULL, GLFW_OSMESA_CONTEXT_API);
    }

    private static GlfwContext open(int platform, int contextApi) throws GlUnavailableException {
        synchronized (GLFW_LOCK) {
            if (users > 0 && initialisedPlatform != platform) throw new GlUnavailableException("GLFW is in use on another platform");
            GlfwContext c = openLocked(platform, contextApi);
            users++;
            initialisedPlatform = platform;
            return c;
        }
    }

    private static GlfwContext openLocked(int platform, int contextApi) throws GlUnavailableException {
        StringBuilder lastError = new StringBuilder();
        GLFWErrorCallback errors = GLFWErrorCallback.create((code, text) -> {
            lastError.setLength(0);
            lastError.append(GLFWErrorCallback.getDescription(text));
        });
        glfwSetErrorCallback(errors);
        glfwInitHint(GLFW_PLATFORM, platform);
        if (users == 0 && !glfwInit()) {
            glfwSetErrorCallback(null);
            errors.free();
            throw new GlUnavailableException("init failed (" + lastError + ")");
        }
        glfwDefaultWindowHints();
        glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
        glfwWindowHint(GLFW_CONTEXT_CREATION_API, contextApi);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        // macOS gives 3.3 only forward-compatible; OSMesa refuses forward-compatible contexts
        boolean forwardCompatible = Platform.get() == Platform.MACOSX && contextApi == GLFW_NATIVE_CONTEXT_API;
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, forwardCompatible ? GLFW_TRUE : GLFW_FALSE);
        long window = glfwCreateWindow(16, 16, "Kitsuke GL", 0, 0);
        if (window == 0) {
            if (users == 0) glfwTerminate();
            glfwSetErrorCallback(null);
            errors.free();
            throw new GlUnavailableException("no 3.3 core context (" + lastError + ")");
        }
        glfwMakeContextCurrent(window);
        try {
            loadFunctions(name -> glfwGetProcAddress(name));
        } catch (GlUnavailableException | RuntimeException e) {
            glfwDestroyWindow(window);
            if (users == 0) glfwTerminate();
            glfwSetErrorCallback(null);
            errors.free();
            throw e;
        }
        // errors matter only while opening: the callback is GLFW's one, shared by every context
        glfwSetErrorCallback(null);
        errors.free();
        return new GlfwContext(window);
    }

    @Override
    public void close() {
        releaseFunctions();
        glfwMakeContextCurrent(0);
        synchronized (GLFW_LOCK) {
            glfwDestroyWindow(window);
            if (--users == 0) glfwTerminate();
        }
    }
}
