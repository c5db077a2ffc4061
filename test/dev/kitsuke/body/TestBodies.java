package dev.kitsuke.body;

import dev.kitsuke.mesh.LengthUnit;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.stream.Stream;

/** Every body in {@code models/} and, when present, {@code ../shared/models}; each loaded once. */
final class TestBodies {
    private static final Map<Path, Body> LOADED = new TreeMap<>();

    private TestBodies() {
    }

    /** @return the repository's root (the working directory of the test run) */
    static Path root() {
        return Path.of(System.getProperty("user.dir"));
    }

    /** @return the shared data folder beside the repository, which may be absent */
    static Path shared() {
        return root().resolve("../shared").normalize();
    }

    /** @return the body files, sorted */
    static Stream<Path> files() {
        List<Path> out = new ArrayList<>();
        for (Path dir : List.of(root().resolve("models"), shared().resolve("models"))) {
            if (!Files.isDirectory(dir)) continue;
            try (Stream<Path> s = Files.list(dir)) {
                s.filter(p -> p.getFileName().toString().endsWith(".obj")).sorted().forEach(out::add);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return out.stream();
    }

    /**
     * @param file a body file
     * @return its body, loaded once per test run
     */
    static synchronized Body body(Path file) {
        return LOADED.computeIfAbsent(file, f -> BodyLoader.load(f, LengthUnit.AUTO, new ArrayList<>()));
    }

    /** @return the default body from {@code models/} */
    static Body defaultBody() {
        return body(root().resolve("models/makehuman-default-apose.obj"));
    }

    /**
     * Points on the body's vertical axis through the torso: the centroid of the torso's vertices
     * between 55% and 75% of the height, at heights over the torso.
     *
     * @param body the body
     * @return #k*3 points
     */
    static float[] torsoAxis(Body body) {
        float[] b = body.bounds(new float[6]);
        float h = b[4] - b[1];
        float[] p = body.mesh().pos;
        double sx = 0, sz = 0;
        int n = 0;
        for (int i = 0; i < p.length; i += 3) {
            float y = p[i + 1] - b[1];
            if (y > 0.55f * h && y < 0.75f * h && Math.abs(p[i]) < 0.12f * h) {
                sx += p[i];
                sz += p[i + 2];
                n++;
            }
        }
        float[] out = new float[3 * 9];
        for (int k = 0; k < 9; k++) {
            out[3 * k] = (float) (sx / n);
            out[3 * k + 1] = b[1] + (0.56f + 0.02f * k) * h;
            out[3 * k + 2] = (float) (sz / n);
        }
        return out;
    }
}
