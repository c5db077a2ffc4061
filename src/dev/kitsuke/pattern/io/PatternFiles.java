package dev.kitsuke.pattern.io;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/** Reads a pattern file by its kind: {@code .svg} (SVG, FreeSewing included) or {@code .json} (GarmentCode). */
public final class PatternFiles {
    private PatternFiles() {
    }

    /**
     * @param file the file
     * @return the pattern, read with default options
     * @throws BadInputException when the file is missing, of an unknown kind, or unusable
     */
    public static Pattern read(Path file) {
        return readImported(file, true).pattern();
    }

    /**
     * Reads a pattern with, for each piece, the file element it came from and its map from the file's
     * coordinates to the piece frame.
     *
     * @param file   the file
     * @param unfold for SVG: unfold FreeSewing parts cut on the fold into whole pieces
     * @return the pattern and its ties to the file
     * @throws BadInputException when the file is missing, of an unknown kind, or unusable
     */
    public static ImportedPattern readImported(Path file, boolean unfold) {
        if (!Files.isRegularFile(file)) throw new BadInputException(file.toString(), "no such file");
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".svg")) return SvgPatternReader.readImported(file, new SvgPatternReader.Options(unfold, true));
        if (name.endsWith(".json")) return GarmentCodeReader.readImported(file);
        throw new BadInputException(file.toString(), "unknown pattern file kind (expected .svg or GarmentCode .json)");
    }
}
