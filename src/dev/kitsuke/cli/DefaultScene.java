package dev.kitsuke.cli;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.mesh.TriMesh;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;

/**
 * The scene the window opens on with no argument: the default character packed in the jar
 * ({@code models/makehuman-default-apose.obj}, metres).
 */
public final class DefaultScene {
    /** The resource path of the default body. */
    public static final String BODY_RESOURCE = "models/makehuman-default-apose.obj";

    private DefaultScene() {
    }

    /**
     * Reads the default body from the class path.
     *
     * @return the body mesh, metres
     * @throws IllegalStateException when the jar lacks it (a broken build, not a user's mistake)
     */
    public static TriMesh body() {
        try (InputStream in = DefaultScene.class.getClassLoader().getResourceAsStream(BODY_RESOURCE)) {
            if (in == null) throw new IllegalStateException("the build lacks " + BODY_RESOURCE);
            return ObjReader.read(in.readAllBytes(), BODY_RESOURCE).mesh();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        } catch (BadInputException e) {
            throw new IllegalStateException("the packed default body is broken: " + e.getMessage(), e);
        }
    }
}
