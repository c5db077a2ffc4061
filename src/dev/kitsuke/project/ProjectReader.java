package dev.kitsuke.project;

import com.fasterxml.jackson.databind.JsonNode;
import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.wrap.GrowthMode;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.TreeMap;

/**
 * Reads project files. A file of a newer schema version, a damaged or truncated one, or one whose
 * parts do not fit together is refused with a {@link BadInputException} naming the file and the
 * field (or line and column); nothing is read in part. The body is only referred to: load it with
 * {@link ProjectBodyLoader}.
 */
public final class ProjectReader {
    private static final Set<String> FIELDS = Set.of("format", "version", "body", "pattern", "strokes", "bones", "garment", "camera", "settings");
    private static final Set<String> BODY = Set.of("source", "file", "sha256", "units", "obj");
    private static final Set<String> STROKE = Set.of("surface", "order", "points", "clothTri", "clothBary");
    private static final Set<String> BONE = Set.of("name", "a", "b", "radius");
    private static final Set<String> GARMENT = Set.of("pattern", "mesh", "cloth", "positions", "pinned", "wrapMillis");
    private static final Set<String> MESH = Set.of("edgeLength", "tri", "cornerUv", "triPiece", "vertexUv", "vertexPiece", "layoutPos");
    private static final Set<String> CLOTH = Set.of("vertexCount", "tri", "restUv", "level", "pendingCorner", "triPiece", "cornerUv");
    private static final Set<String> CAMERA = Set.of("target", "orientation", "distance", "fitted");
    private static final Set<String> SETTINGS = Set.of("edgeLength", "growth", "toggles");

    private ProjectReader() {
    }

    /**
     * @param file a project file
     * @return the project
     * @throws BadInputException when the file is missing, unreadable, of a newer version, damaged or inconsistent
     */
    public static Project read(Path file) {
        byte[] bytes = FileFaults.readAll(file);
        return read(bytes, file.toString());
    }

    /**
     * @param bytes a project file's content
     * @param name  the file's name, for messages
     * @return the project
     * @throws BadInputException when the content is of a newer version, damaged or inconsistent
     */
    public static Project read(byte[] bytes, String name) {
        JsonIn in = new JsonIn(name);
        JsonNode root = in.parse(bytes);
        if (!root.isObject()) throw new BadInputException(name, "not a Kitsuke project (not a JSON object)");
        JsonNode format = root.get("format");
        if (format == null || !format.isTextual() || !format.textValue().equals(ProjectWriter.FORMAT)) {
            throw new BadInputException(name, "not a Kitsuke project (no \"format\": \"" + ProjectWriter.FORMAT + "\")");
        }
        int version = in.integer(root.get("version"), "version");
        if (version > Project.SCHEMA_VERSION) {
            throw new BadInputException(name, "schema version " + version + " is newer than this Kitsuke reads (" + Project.SCHEMA_VERSION
                    + "); open it with a newer Kitsuke");
        }
        if (version < 1) throw in.bad("version", version + " is not a schema version (1.." + Project.SCHEMA_VERSION + ")");
        in.object(root, "", FIELDS);
        BodyRef body = body(in, root.get("body"));
        Pattern pattern = PatternJson.read(in, root.get("pattern"), "pattern");
        StrokeSet strokes = strokes(in, root.get("strokes"));
        BoneSet bones = root.has("bones") ? bones(in, root.get("bones")) : null;
        GarmentState garment = root.has("garment") ? garment(in, root.get("garment"), pattern) : null;
        CameraPose camera = root.has("camera") ? camera(in, root.get("camera")) : null;
        Settings settings = settings(in, root.get("settings"));
        try {
            return new Project(body, pattern, strokes, bones, garment, camera, settings);
        } catch (IllegalArgumentException e) {
            throw in.bad("strokes", e.getMessage());
        }
    }

    private static BodyRef body(JsonIn in, JsonNode n) {
        in.object(n, "body", BODY);
        String source = in.text(n.get("source"), "body.source");
        BodyRef.Kind kind;
        try {
            kind = BodyRef.Kind.valueOf(source.toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw in.bad("body.source", "'" + source + "' is not default, file or embedded");
        }
        LengthUnit units;
        try {
            units = LengthUnit.parse(in.text(n.get("units"), "body.units"), "body.units");
        } catch (BadInputException e) {
            throw in.bad("body.units", e.reason());
        }
        String file = n.has("file") ? in.text(n.get("file"), "body.file") : null;
        String sha = n.has("sha256") ? in.text(n.get("sha256"), "body.sha256") : null;
        String obj = n.has("obj") ? in.text(n.get("obj"), "body.obj") : null;
        try {
            BodyRef ref = new BodyRef(kind, file, sha, obj, units);
            if (kind == BodyRef.Kind.EMBEDDED && !BodyRef.embedded(obj, units).sha256().equals(sha)) {
                throw in.bad("body.obj", "the embedded OBJ does not match its SHA-256 (the file is damaged)");
            }
            return ref;
        } catch (IllegalArgumentException e) {
            throw in.bad("body", e.getMessage());
        }
    }

    private static StrokeSet strokes(JsonIn in, JsonNode n) {
        in.array(n, "strokes");
        List<SurfaceStroke> list = new ArrayList<>();
        for (int i = 0; i < n.size(); i++) {
            String at = "strokes[" + i + "]";
            JsonNode s = in.object(n.get(i), at, STROKE);
            String surface = in.text(s.get("surface"), at + ".surface");
            int order = in.integer(s.get("order"), at + ".order");
            float[] points = in.floats(s.get("points"), at + ".points");
            try {
                switch (surface) {
                    case "body" -> {
                        if (s.has("clothTri") || s.has("clothBary")) throw in.bad(at, "a body stroke has no clothTri or clothBary");
                        list.add(SurfaceStroke.onBody(points, order));
                    }
                    case "cloth" -> list.add(SurfaceStroke.onCloth(points, in.ints(s.get("clothTri"), at + ".clothTri"),
                            in.floats(s.get("clothBary"), at + ".clothBary"), order));
                    default -> throw in.bad(at + ".surface", "'" + surface + "' is not body or cloth");
                }
            } catch (IllegalArgumentException e) {
                throw in.bad(at, e.getMessage());
            }
        }
        return StrokeSet.of(list);
    }

    private static BoneSet bones(JsonIn in, JsonNode n) {
        in.array(n, "bones");
        List<Bone> bones = new ArrayList<>();
        for (int i = 0; i < n.size(); i++) {
            String at = "bones[" + i + "]";
            JsonNode b = in.object(n.get(i), at, BONE);
            float[] a = in.floats(b.get("a"), at + ".a", 3), e = in.floats(b.get("b"), at + ".b", 3);
            try {
                bones.add(new Bone(in.text(b.get("name"), at + ".name"), a[0], a[1], a[2], e[0], e[1], e[2], in.flt(b.get("radius"), at + ".radius")));
            } catch (IllegalArgumentException ex) {
                throw in.bad(at, ex.getMessage());
            }
        }
        return new BoneSet(bones);
    }

    private static GarmentState garment(JsonIn in, JsonNode n, Pattern editorPattern) {
        in.object(n, "garment", GARMENT);
        Pattern pattern = n.has("pattern") ? PatternJson.read(in, n.get("pattern"), "garment.pattern") : editorPattern;
        JsonNode m = in.object(n.get("mesh"), "garment.mesh", MESH);
        PatternMesh mesh;
        try {
            mesh = PatternMesh.of(in.ints(m.get("tri"), "garment.mesh.tri"), in.floats(m.get("cornerUv"), "garment.mesh.cornerUv"),
                    in.ints(m.get("triPiece"), "garment.mesh.triPiece"), in.floats(m.get("vertexUv"), "garment.mesh.vertexUv"),
                    in.ints(m.get("vertexPiece"), "garment.mesh.vertexPiece"), in.floats(m.get("layoutPos"), "garment.mesh.layoutPos"),
                    pattern.pieces().size(), in.dbl(m.get("edgeLength"), "garment.mesh.edgeLength"));
        } catch (IllegalArgumentException e) {
            throw in.bad("garment.mesh", e.getMessage());
        }
        JsonNode c = in.object(n.get("cloth"), "garment.cloth", CLOTH);
        if (c.has("level") != c.has("pendingCorner")) throw in.bad("garment.cloth", "level and pendingCorner go together");
        if (c.has("triPiece") != c.has("cornerUv")) throw in.bad("garment.cloth", "triPiece and cornerUv go together");
        ClothModel model;
        try {
            ClothModel.Builder b = ClothModel.builder().vertexCount(in.integer(c.get("vertexCount"), "garment.cloth.vertexCount"))
                    .triangles(in.ints(c.get("tri"), "garment.cloth.tri")).restCorners(in.floats(c.get("restUv"), "garment.cloth.restUv"));
            if (c.has("level")) b.refinement(in.ints(c.get("level"), "garment.cloth.level"), in.ints(c.get("pendingCorner"), "garment.cloth.pendingCorner"));
            model = b.build();
        } catch (IllegalArgumentException e) {
            throw in.bad("garment.cloth", e.getMessage());
        }
        try {
            float[] pos = in.floats(n.get("positions"), "garment.positions");
            int[] pinned = in.ints(n.get("pinned"), "garment.pinned");
            long millis = in.lng(n.get("wrapMillis"), "garment.wrapMillis");
            if (!c.has("triPiece")) return new GarmentState(pattern, mesh, model, pos, pinned, millis);
            // the mesh's own pieces go with the mesh's triangles: a second set could only disagree
            if (java.util.Arrays.equals(model.tri, mesh.tri())) throw in.bad("garment.cloth.triPiece", "only for a cloth whose triangles are not the mesh's");
            return new GarmentState(pattern, mesh, model, pos, pinned, millis, in.ints(c.get("triPiece"), "garment.cloth.triPiece"),
                    in.floats(c.get("cornerUv"), "garment.cloth.cornerUv"));
        } catch (IllegalArgumentException e) {
            throw in.bad("garment", e.getMessage());
        }
    }

    private static CameraPose camera(JsonIn in, JsonNode n) {
        in.object(n, "camera", CAMERA);
        float[] t = in.floats(n.get("target"), "camera.target", 3), q = in.floats(n.get("orientation"), "camera.orientation", 4);
        try {
            return new CameraPose(t[0], t[1], t[2], q[0], q[1], q[2], q[3], in.flt(n.get("distance"), "camera.distance"),
                    in.bool(n.get("fitted"), "camera.fitted"));
        } catch (IllegalArgumentException e) {
            throw in.bad("camera", e.getMessage());
        }
    }

    private static Settings settings(JsonIn in, JsonNode n) {
        in.object(n, "settings", SETTINGS);
        String g = in.text(n.get("growth"), "settings.growth");
        GrowthMode growth = null;
        for (GrowthMode m : GrowthMode.values()) if (ProjectWriter.growthName(m).equals(g)) growth = m;
        if (growth == null) throw in.bad("settings.growth", "'" + g + "' is not along-body or from-cloth");
        JsonNode t = n.get("toggles");
        if (t == null || !t.isObject()) throw in.bad("settings.toggles", "missing or not an object");
        TreeMap<String, Boolean> toggles = new TreeMap<>();
        for (Iterator<String> it = t.fieldNames(); it.hasNext(); ) {
            String k = it.next();
            toggles.put(k, in.bool(t.get(k), "settings.toggles." + k));
        }
        try {
            return new Settings(in.dbl(n.get("edgeLength"), "settings.edgeLength"), growth, toggles);
        } catch (IllegalArgumentException e) {
            throw in.bad("settings", e.getMessage());
        }
    }
}
