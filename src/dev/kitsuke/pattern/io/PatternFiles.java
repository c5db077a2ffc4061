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
        if (!Files.isRegularFile(file)) throw new BadInputException(file.toString(), "no such file");
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".svg")) return SvgPatternReader.read(file);
        if (name.endsWith(".json")) return GarmentCodeReader.read(file);
        throw new BadInputException(file.toString(), "unknown pattern file kind (expected .svg or GarmentCode .json)");
    }
}
