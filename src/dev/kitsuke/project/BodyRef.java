package dev.kitsuke.project;

import dev.kitsuke.mesh.LengthUnit;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.HexFormat;
import java.util.Objects;

/**
 * Where a project's body comes from: the application's default body, an OBJ file beside the project
 * (a path relative to the project's folder, with the SHA-256 of its content so a changed file is
 * noticed), or an OBJ embedded in the project. Immutable.
 *
 * @param kind   which of the three
 * @param file   for {@link Kind#FILE}: the path relative to the project's folder, '/' separated; else null
 * @param sha256 for {@link Kind#FILE} and {@link Kind#EMBEDDED}: the content's SHA-256, 64 lower-case hex digits; else null
 * @param obj    for {@link Kind#EMBEDDED}: the OBJ text; else null
 * @param units  the unit of the OBJ's coordinates, or {@link LengthUnit#AUTO} to detect it from the height
 */
public record BodyRef(Kind kind, String file, String sha256, String obj, LengthUnit units) {
    /** Where the body comes from. */
    public enum Kind {
        /** The default body built into the application. */
        DEFAULT,
        /** An OBJ file, by a path relative to the project. */
        FILE,
        /** An OBJ embedded in the project. */
        EMBEDDED
    }

    /**
     * @throws IllegalArgumentException when the fields do not fit the kind
     */
    public BodyRef {
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(units, "units");
        if ((kind == Kind.FILE) != (file != null)) throw new IllegalArgumentException("a file path goes with a body file, and only there");
        if ((kind == Kind.EMBEDDED) != (obj != null)) throw new IllegalArgumentException("OBJ text goes with an embedded body, and only there");
        if ((kind == Kind.DEFAULT) != (sha256 == null)) throw new IllegalArgumentException("a body file or embedded body needs its SHA-256");
        if (sha256 != null && !sha256.matches("[0-9a-f]{64}")) throw new IllegalArgumentException("SHA-256 must be 64 lower-case hex digits");
        if (file != null && (file.isEmpty() || file.contains("\\"))) throw new IllegalArgumentException("body path must be non-empty and '/' separated");
    }

    /** @return the application's default body, in metres */
    public static BodyRef defaultBody() {
        return new BodyRef(Kind.DEFAULT, null, null, null, LengthUnit.M);
    }

    /**
     * A body file, referred to relative to the folder the project is saved in.
     *
     * @param projectFile the project file (it need not exist yet)
     * @param bodyFile    the OBJ file
     * @param units       its coordinates' unit, or AUTO
     * @return the reference, with the file's hash
     * @throws IOException when the body file cannot be read
     */
    public static BodyRef ofFile(Path projectFile, Path bodyFile, LengthUnit units) throws IOException {
        return ofFile(projectFile, bodyFile, sha256(Files.readAllBytes(bodyFile)), units);
    }

    /**
     * A body file whose hash is known already (a window keeps it rather than read the file at every save).
     *
     * @param projectFile the project file (it need not exist yet)
     * @param bodyFile    the OBJ file
     * @param sha256      its content's SHA-256, lower-case hex
     * @param units       its coordinates' unit, or AUTO
     * @return the reference
     */
    public static BodyRef ofFile(Path projectFile, Path bodyFile, String sha256, LengthUnit units) {
        Path dir = projectFile.toAbsolutePath().normalize().getParent();
        Path body = bodyFile.toAbsolutePath().normalize();
        String rel;
        try {
            rel = dir.relativize(body).toString();
        } catch (IllegalArgumentException e) {
            // another root (a Windows drive): no relative path exists
            rel = body.toString();
        }
        return new BodyRef(Kind.FILE, rel.replace(bodyFile.getFileSystem().getSeparator(), "/"), sha256, null, units);
    }

    /**
     * @param objText the OBJ content
     * @param units   its coordinates' unit, or AUTO
     * @return an embedded body
     */
    public static BodyRef embedded(String objText, LengthUnit units) {
        return new BodyRef(Kind.EMBEDDED, null, sha256(objText.getBytes(StandardCharsets.UTF_8)), objText, units);
    }

    /**
     * @param projectFile the project file this reference was read from or is written to
     * @return for a body file, where it should be; else null
     */
    public Path resolve(Path projectFile) {
        if (kind != Kind.FILE) return null;
        Path p = Path.of(file.replace("/", projectFile.getFileSystem().getSeparator()));
        return p.isAbsolute() ? p : projectFile.toAbsolutePath().normalize().getParent().resolve(p).normalize();
    }

    /**
     * @param content bytes
     * @return their SHA-256 in lower-case hex
     */
    public static String sha256(byte[] content) {
        try {
            return HexFormat.of().formatHex(MessageDigest.getInstance("SHA-256").digest(content));
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java has SHA-256", e);
        }
    }
}
