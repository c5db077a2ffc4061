package dev.kitsuke.render;

/**
 * No OpenGL 3.3 context could be made: no display, no EGL and no OSMesa driver, or a driver too old.
 * The message is one line that says why, ready to show as "3D view unavailable: &lt;message&gt;".
 */
public final class GlUnavailableException extends Exception {
    private static final long serialVersionUID = 1L;

    /**
     * @param reason why no context could be made, one line
     */
    public GlUnavailableException(String reason) {
        super(reason);
    }
}
