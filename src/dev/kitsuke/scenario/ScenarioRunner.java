package dev.kitsuke.scenario;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Stroke2D;
import dev.kitsuke.pattern.io.ImportedPattern;
import dev.kitsuke.pattern.io.PatternFiles;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import dev.kitsuke.wrap.Wrapper;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.function.Supplier;
import java.util.regex.Matcher;

/**
 * Runs a scenario headless: {@link #load} reads and checks its body, bones, pattern and strokes into a
 * {@link WrapRequest}; {@link #wrap} dresses the body. Neither writes anything.
 * <ul>
 * <li>Body: read in {@code bodyUnits} ({@code auto}: from its height), scaled to metres.</li>
 * <li>Bones: {@code auto} takes the sidecar {@code <name>.bones.json} beside the body when there is one,
 *     else fits bones to the body (none, with a warning, when it does not look like a standing humanoid);
 *     a named file is read as a sidecar (metres, body file frame).</li>
 * <li>Pattern: {@code .svg} (FreeSewing included), GarmentCode {@code *_specification.json}, or a
 *     project file ({@code .kitsuke}: its pattern, in editor layout coordinates, metres).</li>
 * <li>Stroke k (1-based, {@code strokes[k-1]}): its piece by {@link PieceResolver}; its pattern points
 *     from the file's coordinates into the piece frame ({@link ImportedPattern#toPiece}); its body points
 *     from the body file's units to metres, each near the body ({@link BodyPointCheck}).</li>
 * <li>Messages name points by their JSON index from 0 ({@code strokes[0].body[0]} is the first).</li>
 * </ul>
 */
public final class ScenarioRunner {
    /** How the wrap names a stroke pair, or the body stroke of one, in its messages. */
    private static final java.util.regex.Pattern WRAP_STROKE = java.util.regex.Pattern.compile("(body )?stroke (\\d+)");
    /** How the wrap names a point of a stroke (from 1) at the start of its reason. */
    private static final java.util.regex.Pattern WRAP_POINT = java.util.regex.Pattern.compile("(body )?point (\\d+) (.*)");

    private ScenarioRunner() {
    }

    /**
     * Reads a file the scenario names; a fault of the file as a whole (missing, unreadable, not a file)
     * also names the scenario and its field, as {@code scene.json: body: /x/nope.obj: no such file}. A
     * fault inside the file (at a line or element) is told as it is: it names the file and the place.
     */
    private static <T> T reading(String field, Path file, Supplier<T> read) {
        try {
            return read.get();
        } catch (BadInputException e) {
            if (!e.where().equals(file.toString())) throw e;
            throw new BadInputException(field, e.getMessage());
        }
    }

    /**
     * Reads and checks a scenario's inputs.
     *
     * @param s the scenario
     * @return the inputs and the wrap request
     * @throws BadInputException naming the file and the fault
     */
    public static ScenarioInputs load(Scenario s) {
        String name = s.file().toString();
        String patternName = s.pattern().getFileName().toString().toLowerCase(Locale.ROOT);
        if (!patternName.endsWith(".svg") && !patternName.endsWith(".json") && !patternName.endsWith(".kitsuke")) {
            throw new BadInputException(name + ": pattern", "'" + s.pattern().getFileName()
                    + "' is not an .svg, a GarmentCode *_specification.json or a project (.kitsuke)");
        }
        List<String> warnings = new ArrayList<>();
        LengthUnit unit = LengthUnit.parse(s.bodyUnits(), name + ": bodyUnits");
        byte[] bytes = reading(name + ": body", s.body(), () -> FileFaults.readAll(s.body()));
        String bodyName = s.body().toString();
        if (unit == LengthUnit.AUTO) {
            unit = LengthUnit.detect(ObjReader.read(bytes, bodyName).mesh());
            if (unit != LengthUnit.M) warnings.add(bodyName + ": its height says " + unit.symbol() + " (bodyUnits auto); read as " + unit.symbol());
        }
        Body body = BodyLoader.load(bytes, bodyName, unit, warnings);
        // a body no person's size in the units given makes every stroke length fail: say why first
        unit.checkHeight(LengthUnit.height(body.mesh()), name + ": bodyUnits", bodyName);
        BoneSet bones;
        String bonesSource;
        Path sidecar = s.bones() != null ? s.bones() : sidecar(s.body());
        if (s.bones() != null || Files.isRegularFile(sidecar)) {
            bones = reading(name + ": bones", sidecar, () -> BoneSet.load(sidecar));
            bonesSource = sidecar.getFileName().toString();
        } else {
            try {
                bones = BoneSet.fit(body);
                bonesSource = "fitted";
            } catch (BadInputException e) {
                warnings.add(bodyName + ": no bones (" + e.reason() + ")");
                bones = BoneSet.none();
                bonesSource = "none";
            }
        }
        ImportedPattern imported = reading(name + ": pattern", s.pattern(), () -> PatternFiles.readImported(s.pattern(), s.unfoldOnFold()));
        List<Stroke2D> strokes = new ArrayList<>();
        List<float[]> bodyStrokes = new ArrayList<>();
        double[] xy = new double[2];
        for (int k = 0; k < s.strokes().size(); k++) {
            Scenario.StrokePair pair = s.strokes().get(k);
            String at = name + ": strokes[" + k + "]";
            int piece = PieceResolver.resolve(imported, pair.piece(), at + ".piece");
            float[] pts = new float[pair.pattern().length];
            for (int i = 0; i < pts.length; i += 2) {
                imported.toPiece(piece, pair.pattern()[i], pair.pattern()[i + 1], xy);
                pts[i] = finite(xy[0], at + ".pattern[" + i / 2 + "]");
                pts[i + 1] = finite(xy[1], at + ".pattern[" + i / 2 + "]");
            }
            float[] onBody = new float[pair.body().length];
            for (int i = 0; i < onBody.length; i++) onBody[i] = finite(pair.body()[i] * unit.metres(), at + ".body[" + i / 3 + "]");
            BodyPointCheck.check(body, pair.body(), unit, at + ".body");
            strokes.add(new Stroke2D(piece, pts, k + 1));
            bodyStrokes.add(onBody);
        }
        Pattern pattern = imported.pattern().withStrokes(strokes);
        if (pattern.pieces().size() > 1 && pattern.seams().isEmpty()) {
            // a FreeSewing SVG holds no seams: say that its pieces go on apart, before the result shows it
            warnings.add(s.pattern() + ": " + pattern.pieces().size() + " pieces and no seams, so each piece is dressed on its own;"
                    + " sew them in the window (W) and save a project to dress them as one garment");
        }
        WrapRequest request = WrapRequest.of(body, bones, pattern, bodyStrokes, s.edgeLength()).withRelaxIterations(s.relaxIterations())
                .withGrowth(s.growth()).withRefine(s.refine());
        List<Step> steps = StepReader.read(ScenarioReader.tree(s.file()), s.file().toString(), unit.metres());
        try {
            StepRunner.checkTargets(steps, body);
            StepRewrapper.checkBodyPoints(steps, body, unit);
        } catch (BadInputException e) {
            throw new BadInputException(name + ": " + e.where(), e.reason());
        }
        return new ScenarioInputs(s, body, unit, bones, bonesSource, imported, request, steps, warnings);
    }

    /**
     * Wraps the pattern onto the body.
     *
     * @param inputs   the loaded scenario
     * @param listener progress and cancel
     * @return the dressed garment
     * @throws BadInputException when the strokes cannot give a wrap; the message names the scenario
     *                           file and the stroke as the file counts it ({@code strokes[k-1]} for the wrap's stroke k)
     */
    public static WrapResult wrap(ScenarioInputs inputs, WrapListener listener) {
        return wrap(inputs, listener, null);
    }

    /**
     * {@link #wrap(ScenarioInputs, WrapListener)} relaxing on solver threads (the same garment, bit for bit).
     *
     * @param inputs   the loaded scenario
     * @param listener progress and cancel
     * @param threads  the threads, or null for the caller's alone
     * @return the dressed garment
     * @throws BadInputException as {@link #wrap(ScenarioInputs, WrapListener)}
     */
    public static WrapResult wrap(ScenarioInputs inputs, WrapListener listener, SolverThreads threads) {
        try {
            return Wrapper.wrap(inputs.request(), listener, threads);
        } catch (BadInputException e) {
            String where = inFileTerms(e.where()), reason = e.reason();
            Matcher p = WRAP_POINT.matcher(reason);
            if (where.startsWith("strokes[") && p.matches()) {
                // one convention in a scenario's messages: the point's JSON index, strokes[0].pattern[0] for the first
                where += (p.group(1) != null ? ".body[" : ".pattern[") + (Integer.parseInt(p.group(2)) - 1) + "]";
                reason = p.group(3);
            }
            throw new BadInputException(inputs.scenario().file() + ": " + where, reason);
        }
    }

    /**
     * "stroke k" and "body stroke k" (the wrap counts from 1) as the scenario file's {@code strokes[k-1]}
     * and {@code strokes[k-1].body}; anything else as it is.
     */
    static String inFileTerms(String where) {
        Matcher m = WRAP_STROKE.matcher(where);
        if (!m.matches()) return where;
        return "strokes[" + (Integer.parseInt(m.group(2)) - 1) + "]" + (m.group(1) != null ? ".body" : "");
    }

    /** The bones sidecar beside a body file: {@code name.obj} gives {@code name.bones.json}. */
    static Path sidecar(Path body) {
        String n = body.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return body.resolveSibling((dot > 0 ? n.substring(0, dot) : n) + ".bones.json");
    }

    private static float finite(double v, String where) {
        float f = (float) v;
        if (!Float.isFinite(f)) throw new BadInputException(where, "is too large");
        return f;
    }
}
