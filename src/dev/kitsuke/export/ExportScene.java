package dev.kitsuke.export;

import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.pattern.Pattern;

/**
 * What an export writes out: the body, the garment on it (if any) and the pattern.
 *
 * @param body     the body, metres
 * @param bodyUnit the unit of the body's file, in which the garment OBJ is written so that it lies on
 *                 that file's body; never {@link LengthUnit#AUTO}
 * @param garment  the garment, metres, or null when there is none yet
 * @param pattern  the pattern
 * @param camera   the saved 3D view's camera pose (9 floats, as {@code render.Camera.pose} gives), or null
 */
public record ExportScene(TriMesh body, LengthUnit bodyUnit, GarmentSurface garment, Pattern pattern, float[] camera) {
    /**
     * @throws IllegalArgumentException when the unit is {@link LengthUnit#AUTO}
     */
    public ExportScene {
        if (bodyUnit == LengthUnit.AUTO) throw new IllegalArgumentException("the body unit must be resolved");
    }
}
