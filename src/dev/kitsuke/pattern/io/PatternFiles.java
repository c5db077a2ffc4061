package dev.kitsuke.pattern.io;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.project.Project;
import dev.kitsuke.project.ProjectReader;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Reads a pattern file by its kind: {@code .svg} (SVG, FreeSewing included), {@code .json} (GarmentCode)
 * or {@code .kitsuke} (the pattern of a project file; its file coordinates are the editor layout's, in
 * metres, y up).
 */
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
        FileFaults.requireFile(file);
        String name = file.getFileName().toString().toLowerCase(Locale.ROOT);
        if (name.endsWith(".svg")) return SvgPatternReader.readImported(file, new SvgPatternReader.Options(unfold, true));
        if (name.endsWith(".json")) return GarmentCodeReader.readImported(file);
        if (name.endsWith(Project.EXTENSION)) return fromProject(ProjectReader.read(file).pattern());
        throw new BadInputException(file.toString(), "unknown pattern file kind (expected .svg, GarmentCode .json or .kitsuke)");
    }

    /** A project's pattern: each piece tied to the layout by the inverse of its placement. */
    private static ImportedPattern fromProject(Pattern p) {
        List<String> sources = new ArrayList<>();
        List<double[]> maps = new ArrayList<>();
        for (Piece pc : p.pieces()) {
            double c = Math.cos(pc.rotation()), s = Math.sin(pc.rotation());
            sources.add(null);
            maps.add(new double[] {c, s, -(c * pc.tx() + s * pc.ty()), -s, c, s * pc.tx() - c * pc.ty()});
        }
        return new ImportedPattern(p, sources, maps);
    }
}
