package dev.kitsuke.cloth;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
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

/** Every body in {@code models/} and, when present, {@code ../shared/models}; each loaded once per run. */
final class ClothTestBodies {
    private static final Map<Path, Body> LOADED = new TreeMap<>();

    private ClothTestBodies() {
    }

    /** @return the body files, sorted (the arguments of the parameterized tests) */
    static Stream<Path> files() {
        Path root = Path.of(System.getProperty("user.dir"));
        List<Path> out = new ArrayList<>();
        for (Path dir : List.of(root.resolve("models"), root.resolve("../shared/models").normalize())) {
            if (!Files.isDirectory(dir)) continue;
            try (Stream<Path> s = Files.list(dir)) {
                s.filter(p -> p.getFileName().toString().endsWith(".obj")).sorted().forEach(out::add);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return out.stream();
    }

    /** @return the body of a file, loaded once */
    static synchronized Body body(Path file) {
        return LOADED.computeIfAbsent(file, f -> BodyLoader.load(f, LengthUnit.AUTO, new ArrayList<>()));
    }

    /** @return the height of the body's top above y = 0 */
    static float top(Body body) {
        return body.mesh().bounds(new float[6])[4];
    }

    /** A tube around the trunk from waist to chest (62% to 70% of the height), starting as a circle that cuts into the sides. */
    static GridCloth torsoTube(Body body, int around, int rows) {
        float h = top(body);
        return GridCloth.aroundBand(body.mesh(), 0.62f * h, 0.70f * h, around, rows, 1.0f, 1.0f);
    }
}
