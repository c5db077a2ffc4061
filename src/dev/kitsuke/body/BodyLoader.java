package dev.kitsuke.body;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.mesh.TriMesh;
import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Loads a body from OBJ: reads it ({@link ObjReader}), converts its units to metres (detected from
 * the height with {@link LengthUnit#AUTO}), turns shells that face inward the right way out, and
 * reports what it did in warning lines: rescaling, extra shells (eyes and a mouth cavity inside a
 * head are kept: they do not change the inside test), holes.
 */
public final class BodyLoader {
    /** Class-path location of the embedded default body. */
    public static final String DEFAULT_RESOURCE = "/models/makehuman-default-apose.obj";

    private BodyLoader() {
    }

    /**
     * Loads a body file.
     *
     * @param file     the OBJ file
     * @param unit     the unit of its coordinates, or {@link LengthUnit#AUTO}
     * @param warnings receives one line per thing worth telling the user
     * @return the body, in metres
     * @throws BadInputException when the file cannot be read or is not a valid OBJ
     */
    public static Body load(Path file, LengthUnit unit, List<String> warnings) {
        return build(ObjReader.read(file).mesh(), file.toString(), unit, warnings);
    }

    /**
     * Loads a body from OBJ bytes.
     *
     * @param bytes    the OBJ content
     * @param name     the name to use in messages
     * @param unit     the unit of its coordinates, or {@link LengthUnit#AUTO}
     * @param warnings receives the warning lines
     * @return the body, in metres
     * @throws BadInputException when the content is not a valid OBJ
     */
    public static Body load(byte[] bytes, String name, LengthUnit unit, List<String> warnings) {
        return build(ObjReader.read(bytes, name).mesh(), name, unit, warnings);
    }

    /**
     * Loads the embedded default body (MakeHuman's default human, A-pose). Its inner shells (eyes, a
     * mouth cavity) are known and kept, as for any body; they are not reported, since nobody chose this
     * body and nothing is to be done about them (the same OBJ opened as a file is reported).
     *
     * @param warnings where warning lines go; the built-in body gives none
     * @return the body
     * @throws IllegalStateException when the jar lacks it (a build fault, not a user's)
     */
    public static Body loadDefault(List<String> warnings) {
        try (InputStream in = BodyLoader.class.getResourceAsStream(DEFAULT_RESOURCE)) {
            if (in == null) throw new IllegalStateException("resource " + DEFAULT_RESOURCE + " is missing");
            return load(in.readAllBytes(), DEFAULT_RESOURCE.substring(1), LengthUnit.M, new ArrayList<>());
        } catch (IOException e) {
            throw new IllegalStateException("cannot read resource " + DEFAULT_RESOURCE, e);
        }
    }

    private static Body build(TriMesh mesh, String name, LengthUnit unit, List<String> warnings) {
        double h = LengthUnit.height(mesh);
        LengthUnit u = unit;
        if (u == LengthUnit.AUTO) {
            u = LengthUnit.detect(mesh);
            if (u != LengthUnit.M) {
                warnings.add(String.format(Locale.ROOT, "%s: height %.4g in file units is not a human's in metres; read as %s "
                        + "(scaled by %s to %.2f m; give the units to override)", name, h, u.symbol(), u.metres(), h * u.metres()));
            }
        }
        double hm = h * u.metres();
        String fault = u.heightFault(hm);
        if (fault != null) warnings.add(name + ": " + fault);
        if (u != LengthUnit.M) mesh = mesh.scaled((float) u.metres());
        mesh = ShellReport.orient(mesh, name, warnings);
        return new Body(mesh);
    }
}
