package dev.kitsuke.project;

import dev.kitsuke.body.Bone;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.io.AtomicFiles;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.wrap.GrowthMode;
import dev.kitsuke.wrap.SurfaceStroke;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.Locale;
import java.util.Map;
import java.util.function.UnaryOperator;

/**
 * Writes project files (format in the README, "Projects"): atomically (a temporary file beside the
 * target, forced to disk, renamed over it), and deterministically: the same project gives the same
 * bytes, fields in a fixed order, numbers in the shortest text that reads back to the same bits.
 */
public final class ProjectWriter {
    /** The value of the {@code format} field. */
    static final String FORMAT = "kitsuke-project";

    private ProjectWriter() {
    }

    /**
     * Writes a project file atomically: on any failure the previous file, if any, is as it was.
     *
     * @param project the project
     * @param file    the file to write
     * @throws IOException when it cannot be written
     */
    public static void write(Project project, Path file) throws IOException {
        write(project, file, UnaryOperator.identity());
    }

    /** As {@link #write(Project, Path)}, through a stream wrapper (tests: a stream that fails midway). */
    static void write(Project project, Path file, UnaryOperator<OutputStream> through) throws IOException {
        AtomicFiles.write(file, out -> writeTo(project, through.apply(out)));
    }

    /**
     * @param project the project
     * @return the file's bytes
     */
    public static byte[] toBytes(Project project) {
        ByteArrayOutputStream out = new ByteArrayOutputStream(1 << 16);
        try {
            writeTo(project, out);
        } catch (IOException e) {
            throw new UncheckedIOException("writing to memory failed", e);
        }
        return out.toByteArray();
    }

    /**
     * Writes the document to a stream (not closed).
     *
     * @param project the project
     * @param stream  where to write
     * @throws IOException when the stream fails
     */
    public static void writeTo(Project project, OutputStream stream) throws IOException {
        try (JsonOut out = new JsonOut(stream)) {
            out.begin().field("format", FORMAT).field("version", Project.SCHEMA_VERSION);
            body(out, project.body());
            PatternJson.write(out, "pattern", project.pattern());
            strokes(out, project);
            if (project.bones() != null) bones(out, project);
            if (project.garment() != null) garment(out, project);
            if (project.camera() != null) camera(out, project.camera());
            settings(out, project.settings());
            out.end().finish();
        }
    }

    private static void body(JsonOut out, BodyRef b) throws IOException {
        out.begin("body").field("source", b.kind().name().toLowerCase(Locale.ROOT));
        if (b.file() != null) out.field("file", b.file());
        if (b.sha256() != null) out.field("sha256", b.sha256());
        out.field("units", b.units().symbol());
        if (b.obj() != null) out.field("obj", b.obj());
        out.end();
    }

    private static void strokes(JsonOut out, Project p) throws IOException {
        out.beginArray("strokes");
        for (SurfaceStroke s : p.strokes().strokes()) {
            out.item().field("surface", s.surface().name().toLowerCase(Locale.ROOT)).field("order", s.order()).field("points", s.points());
            if (s.clothTri() != null) out.field("clothTri", s.clothTri()).field("clothBary", s.clothBary());
            out.end();
        }
        out.endArray();
    }

    private static void bones(JsonOut out, Project p) throws IOException {
        out.beginArray("bones");
        for (Bone b : p.bones().bones()) {
            out.item().field("name", b.name()).field("a", new float[] {b.ax(), b.ay(), b.az()})
                    .field("b", new float[] {b.bx(), b.by(), b.bz()}).field("radius", b.radius()).end();
        }
        out.endArray();
    }

    private static void garment(JsonOut out, Project p) throws IOException {
        GarmentState g = p.garment();
        out.begin("garment");
        // the garment's own pattern only where it differs from the editor's (after edits since the wrap)
        if (!g.pattern().equals(p.pattern())) PatternJson.write(out, "pattern", g.pattern());
        PatternMesh m = g.mesh();
        out.begin("mesh").field("edgeLength", m.edgeLength()).field("tri", m.tri()).field("cornerUv", m.cornerUv())
                .field("triPiece", m.triPiece()).field("vertexUv", m.vertexUv()).field("vertexPiece", m.vertexPiece())
                .field("layoutPos", m.layoutPos()).end();
        ClothModel c = g.model();
        out.begin("cloth").field("vertexCount", c.vertexCount).field("tri", c.tri).field("restUv", c.restUv);
        if (refined(c)) out.field("level", c.level).field("pendingCorner", c.pendingCorner);
        // a cloth with other triangles than the mesh's (refined) keeps their pieces and rest corners itself
        if (!g.unrefined() && g.triPiece() != null) out.field("triPiece", g.triPiece()).field("cornerUv", g.cornerUv());
        out.end().field("positions", g.positions()).field("pinned", g.pinned()).field("wrapMillis", g.wrapMillis()).end();
    }

    /** Whether the cloth carries refinement bookkeeping (else its levels are 0 and nothing is pending). */
    static boolean refined(ClothModel c) {
        for (int i = 0; i < c.level.length; i++) if (c.level[i] != 0 || c.pendingCorner[i] != -1) return true;
        return false;
    }

    private static void camera(JsonOut out, CameraPose c) throws IOException {
        out.begin("camera").field("target", new float[] {c.tx(), c.ty(), c.tz()}).field("orientation", new float[] {c.qx(), c.qy(), c.qz(), c.qw()})
                .field("distance", c.distance()).field("fitted", c.fitted()).end();
    }

    private static void settings(JsonOut out, Settings s) throws IOException {
        out.begin("settings").field("edgeLength", s.edgeLength()).field("growth", growthName(s.growth())).begin("toggles");
        for (Map.Entry<String, Boolean> e : s.toggles().entrySet()) out.field(e.getKey(), e.getValue().booleanValue());
        out.end().end();
    }

    /** @return the file's name for a growth mode: {@code along-body} or {@code from-cloth} */
    static String growthName(GrowthMode g) {
        return g.name().toLowerCase(Locale.ROOT).replace('_', '-');
    }
}
