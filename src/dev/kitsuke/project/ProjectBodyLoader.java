package dev.kitsuke.project;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

/**
 * Loads a project's body from its reference: the default body, the OBJ beside the project (its
 * SHA-256 checked: a changed file is loaded with a warning, since the garment was made on the old one),
 * or the OBJ embedded in the project.
 */
public final class ProjectBodyLoader {
    /** The body file a project refers to is not where the project says. */
    public static final class MissingBodyException extends BadInputException {
        private static final long serialVersionUID = 1L;
        private final transient Path expected;

        MissingBodyException(Path projectFile, Path expected) {
            super(expected.toString(), "no such file (the body of " + projectFile + "; moved or deleted?)");
            this.expected = expected;
        }

        /** @return where the body file should have been */
        public Path expected() {
            return expected;
        }
    }

    private ProjectBodyLoader() {
    }

    /**
     * @param ref         the body reference
     * @param projectFile the project file it was read from (body paths are relative to its folder)
     * @param warnings    receives lines worth telling the user (units, a changed body file)
     * @return the body, metres
     * @throws MissingBodyException when the body file is not there
     * @throws BadInputException    when the body cannot be read
     */
    public static Body load(BodyRef ref, Path projectFile, List<String> warnings) {
        return switch (ref.kind()) {
            case DEFAULT -> BodyLoader.loadDefault(warnings);
            case EMBEDDED -> BodyLoader.load(ref.obj().getBytes(StandardCharsets.UTF_8), projectFile + " (embedded body)", ref.units(), warnings);
            case FILE -> {
                Path file = ref.resolve(projectFile);
                if (!Files.isRegularFile(file)) throw new MissingBodyException(projectFile, file);
                yield loadFile(ref, file, warnings);
            }
        };
    }

    /**
     * Loads a body file in place of the one a project names (the user said where it went).
     *
     * @param ref      the project's body reference (for its units and hash)
     * @param file     the OBJ to load
     * @param warnings receives lines worth telling the user
     * @return the body
     * @throws BadInputException when the file cannot be read
     */
    public static Body loadFile(BodyRef ref, Path file, List<String> warnings) {
        byte[] bytes = FileFaults.readAll(file);
        if (ref.sha256() != null && !ref.sha256().equals(BodyRef.sha256(bytes))) {
            warnings.add(file + ": not the body file the project was saved with (its content changed); the garment may not fit it");
        }
        return BodyLoader.load(bytes, file.toString(), ref.units(), warnings);
    }
}
