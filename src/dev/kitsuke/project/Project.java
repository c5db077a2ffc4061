package dev.kitsuke.project;

import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.util.List;
import java.util.Objects;

/**
 * A dressing session as a project file holds it. Immutable (its parts are immutable values, and the
 * garment's arrays are not changed after reading).
 *
 * @param body     the body it dresses
 * @param pattern  the pattern in the editor
 * @param strokes  the strokes drawn in the 3D view, on the body and on the cloth
 * @param bones    the body's capsule bones, or null for the default (the body's sidecar, else fitted)
 * @param garment  the garment on the body, or null when there is none
 * @param camera   the 3D view's camera, or null for the default framing
 * @param settings edge length, growth mode and view toggles
 */
public record Project(BodyRef body, Pattern pattern, StrokeSet strokes, BoneSet bones, GarmentState garment, CameraPose camera,
                      Settings settings) {
    /** The schema version this program writes and the newest it reads. */
    public static final int SCHEMA_VERSION = 1;
    /** The file name extension of project files. */
    public static final String EXTENSION = ".kitsuke";

    /**
     * @throws NullPointerException when the body, pattern, strokes or settings are missing
     * @throws IllegalArgumentException when a cloth stroke names a triangle the garment lacks, or there
     *                                  are cloth strokes and no garment
     */
    public Project {
        Objects.requireNonNull(body, "body");
        Objects.requireNonNull(pattern, "pattern");
        Objects.requireNonNull(strokes, "strokes");
        Objects.requireNonNull(settings, "settings");
        int triangles = garment == null ? 0 : garment.model().triangleCount();
        for (SurfaceStroke s : strokes.strokes()) {
            if (s.surface() != Surface.CLOTH) continue;
            if (garment == null) throw new IllegalArgumentException("cloth stroke " + s.order() + " but no garment");
            for (int f : s.clothTri()) {
                if (f < 0 || f >= triangles) throw new IllegalArgumentException("cloth stroke " + s.order() + " names triangle " + f + " of " + triangles);
            }
        }
    }

    /**
     * @param g the garment, or null
     * @return this project with another garment
     */
    public Project withGarment(GarmentState g) {
        return new Project(body, pattern, strokes, bones, g, camera, settings);
    }

    /**
     * @param b the body
     * @return this project with another body reference
     */
    public Project withBody(BodyRef b) {
        return new Project(b, pattern, strokes, bones, garment, camera, settings);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Project p && body.equals(p.body) && pattern.equals(p.pattern) && strokes.equals(p.strokes)
                && sameBones(bones, p.bones) && Objects.equals(garment, p.garment) && Objects.equals(camera, p.camera)
                && settings.equals(p.settings);
    }

    @Override
    public int hashCode() {
        return Objects.hash(body, pattern, strokes, garment, camera, settings);
    }

    /** Bones have no value equality of their own: compare names, ends and radii. */
    private static boolean sameBones(BoneSet a, BoneSet b) {
        if (a == null || b == null) return a == b;
        List<Bone> x = a.bones(), y = b.bones();
        if (x.size() != y.size()) return false;
        for (int i = 0; i < x.size(); i++) {
            Bone p = x.get(i), q = y.get(i);
            if (!p.name().equals(q.name()) || p.ax() != q.ax() || p.ay() != q.ay() || p.az() != q.az() || p.bx() != q.bx()
                    || p.by() != q.by() || p.bz() != q.bz() || p.radius() != q.radius()) return false;
        }
        return true;
    }
}
