package dev.kitsuke.render;

import dev.kitsuke.io.BadInputException;
import java.util.ArrayList;
import java.util.List;
import org.lwjgl.opengl.GL;
import org.lwjgl.opengl.GL11C;
import org.lwjgl.system.Configuration;
import org.lwjgl.system.FunctionProvider;

/**
 * An OpenGL 3.3 core context current on the thread that made it, with no visible window: all
 * drawing goes to framebuffer objects. {@link #open()} tries, in order, a hidden GLFW window (only
 * when an X display is set), EGL surfaceless, and OSMesa through GLFW's null platform.
 * <p>
 * Use a context only on the thread that opened it, and close it there.
 */
abstract class GlContext implements AutoCloseable {
    /** LWJGL loads the GL library once for the process; contexts on other threads share it (guarded by the lock). */
    private static final Object FUNCTIONS_LOCK = new Object();
    private static int functionUsers;

    static {
        // load GL functions ourselves, from the provider of the context that is made, so that a
        // missing libGL is a caught failure and not an error in a static initializer
        Configuration.OPENGL_EXPLICIT_INIT.set(true);
        Configuration.EGL_EXPLICIT_INIT.set(true);
    }

    /** The kinds of context, as the system property kitsuke.gl names them. */
    static final List<String> KINDS = List.of("glfw", "egl", "osmesa", "none");
    private String description = "";

    /**
     * Opens the first kind of context that works on this machine and makes it current.
     *
     * @return the context, current on the calling thread
     * @throws GlUnavailableException when none works; the message lists why each failed
     * @throws BadInputException when the system property kitsuke.gl names no kind of context
     */
    static GlContext open() throws GlUnavailableException {
        String display = System.getenv("DISPLAY");
        List<String> kinds = new ArrayList<>();
        if (display != null && !display.isBlank()) kinds.add("glfw");
        kinds.add("egl");
        kinds.add("osmesa");
        String only = System.getProperty("kitsuke.gl", "").strip().toLowerCase(java.util.Locale.ROOT);
        if (!only.isEmpty()) {
            // a mistyped kind is the user's mistake, not a machine without OpenGL
            if (!KINDS.contains(only)) throw new BadInputException("-Dkitsuke.gl=" + only, "unknown kind of OpenGL context (glfw, egl, osmesa, or none for none)");
            kinds = List.of(only);
        }
        List<String> why = new ArrayList<>();
        for (String kind : kinds) {
            try {
                return open(kind);
            } catch (GlUnavailableException | RuntimeException | LinkageError e) {
                why.add(kind + ": " + e.getMessage());
            }
        }
        throw new GlUnavailableException("no OpenGL 3.3 context (" + String.join("; ", why) + ")");
    }

    private static GlContext open(String kind) throws GlUnavailableException {
        return switch (kind) {
            case "glfw" -> GlfwContext.hiddenWindow().describe("GLFW hidden window");
            case "egl" -> EglContext.surfaceless().describe("EGL surfaceless");
            case "osmesa" -> GlfwContext.osMesa().describe("OSMesa");
            // as on a machine without OpenGL: what the commands and the window do then
            case "none" -> throw new GlUnavailableException("none asked for (-Dkitsuke.gl=none)");
            default -> throw new GlUnavailableException("unknown kind '" + kind + "' in kitsuke.gl (glfw, egl or osmesa)");
        };
    }

    /**
     * Loads the GL functions of the current context and checks its version.
     *
     * @param functions where the context's functions come from
     * @throws GlUnavailableException when the context is older than 3.3
     */
    static void loadFunctions(FunctionProvider functions) throws GlUnavailableException {
        synchronized (FUNCTIONS_LOCK) {
            if (functionUsers == 0) GL.create(functions);
            functionUsers++;
        }
        try {
            if (!GL.createCapabilities().OpenGL33) {
                throw new GlUnavailableException("OpenGL 3.3 not supported (" + GL11C.glGetString(GL11C.GL_VERSION) + ")");
            }
        } catch (GlUnavailableException | RuntimeException e) {
            releaseFunctions();
            throw e;
        }
    }

    /** Forgets this thread's GL functions; the last context to close unloads the GL library. */
    static void releaseFunctions() {
        GL.setCapabilities(null);
        synchronized (FUNCTIONS_LOCK) {
            if (--functionUsers == 0) GL.destroy();
        }
    }

    final GlContext describe(String kind) {
        description = GL11C.glGetString(GL11C.GL_RENDERER) + ", OpenGL " + GL11C.glGetString(GL11C.GL_VERSION) + ", " + kind;
        return this;
    }

    /** @return renderer, version and kind of context, for the status bar and logs */
    String description() {
        return description;
    }

    /** Releases the context and the libraries it loaded; call on the thread that opened it. */
    @Override
    public abstract void close();
}
