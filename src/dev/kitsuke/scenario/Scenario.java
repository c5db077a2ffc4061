package dev.kitsuke.scenario;

import dev.kitsuke.wrap.GrowthMode;
import java.nio.file.Path;
import java.util.List;

/**
 * A headless dressing scenario (format version 1), with every path resolved against the scenario
 * file's folder and every default filled in. See README, "Scenario format".
 *
 * @param file            the scenario file itself
 * @param body            the body OBJ
 * @param bodyUnits       {@code m}, {@code cm}, {@code mm}, {@code dm} or {@code auto}
 * @param bones           a bones sidecar, or null for "auto" (the body's sidecar if present, else fitted)
 * @param pattern         the pattern file (.svg, GarmentCode specification, or a project file)
 * @param unfoldOnFold    whether pieces cut on the fold are unfolded into whole pieces
 * @param edgeLength      target cloth edge length in metres
 * @param strokes         the stroke pairs, in order (pair k is pattern stroke k with body stroke k)
 * @param relaxIterations relaxation iterations after the wrap
 * @param growth          how the garment grows from the cloth placed under the strokes (default along the body)
 * @param refine          whether the wrap refines the cloth (adaptive √3) where its edges may cut into the body
 */
public record Scenario(Path file, Path body, String bodyUnits, Path bones, Path pattern, boolean unfoldOnFold,
                       double edgeLength, List<StrokePair> strokes, int relaxIterations, GrowthMode growth, boolean refine) {

    /**
     * One pair of corresponding strokes.
     *
     * @param piece   a piece name or a 0-based index, as written in the file
     * @param pattern #P*2 points in the pattern file's own coordinates and units
     * @param body    #Q*3 points in the body file's coordinates (each goes to the nearest surface point)
     */
    public record StrokePair(String piece, double[] pattern, double[] body) {
    }
}
