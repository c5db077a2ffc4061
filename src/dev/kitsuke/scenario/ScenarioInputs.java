package dev.kitsuke.scenario;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.pattern.io.ImportedPattern;
import dev.kitsuke.wrap.WrapRequest;
import java.util.List;

/**
 * A scenario's inputs, loaded and checked: everything a wrap needs, and what it takes to write the
 * garment back in the body file's units.
 *
 * @param scenario    the scenario
 * @param body        the body, in metres
 * @param bodyUnit    the unit the body file was read in ({@code auto} resolved), never {@link LengthUnit#AUTO}
 * @param bones       the bones the wrap uses (may be {@link BoneSet#none()})
 * @param bonesSource where they came from: the sidecar or bones file's name, {@code fitted}, or {@code none}
 * @param pattern     the pattern as read, with its ties to the file; its strokes are not set
 * @param request     the wrap request: the pattern with the scenario's strokes in the piece frames, the
 *                    body strokes in metres
 * @param steps       the scenario's steps, run after the wrap (points in metres), checked
 * @param warnings    lines worth telling the user (a rescaled body, bones that could not be fitted)
 */
public record ScenarioInputs(Scenario scenario, Body body, LengthUnit bodyUnit, BoneSet bones, String bonesSource,
                             ImportedPattern pattern, WrapRequest request, List<Step> steps, List<String> warnings) {
    /**
     * @param scenario    the scenario
     * @param body        the body
     * @param bodyUnit    the resolved unit
     * @param bones       the bones
     * @param bonesSource where they came from
     * @param pattern     the pattern as read
     * @param request     the wrap request
     * @param steps       the steps (copied)
     * @param warnings    the warning lines (copied)
     */
    public ScenarioInputs {
        if (bodyUnit == LengthUnit.AUTO) throw new IllegalArgumentException("the body unit must be resolved");
        steps = List.copyOf(steps);
        warnings = List.copyOf(warnings);
    }
}
