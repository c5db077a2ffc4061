package dev.kitsuke.ui;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.project.BodyRef;
import dev.kitsuke.project.CameraPose;
import dev.kitsuke.project.GarmentState;
import dev.kitsuke.project.Project;
import dev.kitsuke.project.ProjectBodyLoader;
import dev.kitsuke.project.Settings;
import dev.kitsuke.ui.editor.PatternEditor;
import dev.kitsuke.wrap.GrowthMode;
import dev.kitsuke.wrap.WrapResult;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * The window's state gathered into a {@link Project} and put back from one. Gathering runs on the
 * event thread and copies what it takes (the garment's positions included), so the project can be
 * written on another thread; loading a project's body and garment runs off the event thread, showing
 * it on it.
 */
final class ProjectState {
    /** Toggles of the pattern editor, by the names a project gives them. */
    static final String SNAPPING = "snapping", PATTERN_MESH = "patternMesh";

    /** A project loaded and ready to show. */
    record Loaded(Project project, Body body, Path bodyFile, String bodyName, Garment garment, BoneSet bones, List<String> warnings) {
    }

    /** Body hashes by file, so a save does not read the body file again while it has not changed. */
    private final Map<Path, String> hashes = new HashMap<>();
    private final Map<Path, Long> stamps = new HashMap<>();

    /**
     * @param frame  the window
     * @param target the file the project goes to (body paths are written relative to it)
     * @return the project as the window holds it now
     * @throws IOException when the body file cannot be read for its hash
     */
    Project gather(MainFrame frame, Path target) throws IOException {
        DressingPane d = frame.dressing();
        DressingPane.Scene scene = d.scene();
        BodyRef body = scene.bodyFile() == null ? BodyRef.defaultBody()
                : BodyRef.ofFile(target, scene.bodyFile(), hash(scene.bodyFile()), LengthUnit.AUTO);
        PatternEditor editor = frame.editor();
        Pattern pattern = editor.document().pattern();
        GarmentState garment = null;
        Garment g = scene.garment();
        if (g != null) {
            Garment.Snapshot s = g.snapshot();
            garment = GarmentState.of(g.pattern(), g.mesh(), g.model(), s.pos(), s.pinned(), g.result().millis(), g.result().triPiece(),
                    g.result().cornerUv());
        }
        CameraPose camera = frame.view3d().unavailableReason() == null ? CameraPose.of(frame.view3d().camera().pose(new float[9])) : null;
        Map<String, Boolean> toggles = new HashMap<>();
        for (Map.Entry<String, ToggleAction> e : toggles(frame).entrySet()) toggles.put(e.getKey(), e.getValue().isOn());
        toggles.put(SNAPPING, editor.snapper().isEnabled());
        toggles.put(PATTERN_MESH, editor.meshOverlay().isEnabled());
        boolean flat = toggles.remove("growFlat");
        double edge = Math.max(Settings.MIN_EDGE, Math.min(Settings.MAX_EDGE, editor.meshOverlay().edgeLength()));
        Settings settings = Settings.of(edge, flat ? GrowthMode.FROM_CLOTH : GrowthMode.ALONG_BODY, toggles);
        return new Project(body, pattern, scene.strokes(), d.bonesNow(), garment, camera, settings);
    }

    private String hash(Path bodyFile) throws IOException {
        long stamp = Files.getLastModifiedTime(bodyFile).toMillis() ^ Files.size(bodyFile);
        if (!Long.valueOf(stamp).equals(stamps.get(bodyFile))) {
            hashes.put(bodyFile, BodyRef.sha256(Files.readAllBytes(bodyFile)));
            stamps.put(bodyFile, stamp);
        }
        return hashes.get(bodyFile);
    }

    /** The window's toggles by name: wireframe and bones, the strain maps, growFlat. */
    private static Map<String, ToggleAction> toggles(MainFrame frame) {
        Map<String, ToggleAction> all = new HashMap<>(frame.projectToggles());
        all.putAll(frame.dressing().projectToggles());
        return all;
    }

    /**
     * Loads a project's body, bones and garment (worker thread).
     *
     * @param p        the project
     * @param readFrom the file it was read from (its body path is relative to it)
     * @param bodyFile where its body file is instead, or null to take the project's
     * @return what to show
     * @throws BadInputException when the body cannot be loaded or the garment does not fit it
     */
    static Loaded load(Project p, Path readFrom, Path bodyFile) {
        List<String> warnings = new ArrayList<>();
        BodyRef ref = p.body();
        Body body = bodyFile != null ? ProjectBodyLoader.loadFile(ref, bodyFile, warnings) : ProjectBodyLoader.load(ref, readFrom, warnings);
        Path file = bodyFile != null ? bodyFile : ref.resolve(readFrom);
        String name = file == null ? (ref.kind() == BodyRef.Kind.DEFAULT ? "default character" : "embedded body") : file.getFileName().toString();
        BoneSet bones = p.bones();
        Garment garment = null;
        if (p.garment() != null) {
            if (bones == null) bones = fitted(body, file);
            GarmentState g = p.garment();
            ClothState state = g.state();
            ClothQuality q = ClothQuality.measure(g.model(), g.positions(), body, bones);
            // a refined cloth from a project that did not keep its triangles' pieces has the mesh's, which cover fewer triangles
            WrapResult r = g.triPiece() != null ? new WrapResult(g.mesh(), g.model(), state, q, g.wrapMillis(), g.triPiece(), g.cornerUv())
                    : new WrapResult(g.mesh(), g.model(), state, q, g.wrapMillis());
            garment = new Garment(r, g.pattern(), body, bones, RelaxParams.defaults());
        }
        // an embedded body has no file to look for a sidecar beside
        return new Loaded(p, body, ref.kind() == BodyRef.Kind.EMBEDDED ? null : file, name, garment, bones, warnings);
    }

    private static BoneSet fitted(Body body, Path file) {
        try {
            return file == null ? BoneSet.fit(body) : BoneSet.loadOrFit(file, body, new ArrayList<>());
        } catch (BadInputException e) {
            return BoneSet.none();
        }
    }

    /**
     * Shows a loaded project in the window (event thread), posting no edit.
     *
     * @param frame the window
     * @param l     the project loaded
     */
    static void apply(MainFrame frame, Loaded l) {
        Project p = l.project();
        frame.showScene(l.body(), l.bodyName(), l.warnings(), new DressingPane.Scene(l.body(), l.bodyFile(), l.garment(), p.strokes()), l.bones());
        PatternEditor editor = frame.editor();
        editor.open(p.pattern());
        Settings s = p.settings();
        editor.meshOverlay().setEdgeLength(s.edgeLength(), p.pattern());
        for (Map.Entry<String, ToggleAction> e : toggles(frame).entrySet()) {
            boolean on = e.getKey().equals("growFlat") ? s.growth() == GrowthMode.FROM_CLOTH : s.toggle(e.getKey(), e.getValue().isOn());
            if (on != e.getValue().isOn()) e.getValue().setOn(on);
        }
        editor.setSnapping(s.toggle(SNAPPING, editor.snapper().isEnabled()));
        if (s.toggle(PATTERN_MESH, editor.meshOverlay().isEnabled()) != editor.meshOverlay().isEnabled()) {
            editor.setWireframe(!editor.meshOverlay().isEnabled());
        }
        if (p.camera() != null && frame.view3d().unavailableReason() == null) {
            frame.view3d().camera().setPose(p.camera().toArray());
            frame.view3d().requestFrame();
        }
    }
}
