package dev.kitsuke.scenario;

import com.fasterxml.jackson.databind.JsonNode;
import dev.kitsuke.drag.DragMode;
import dev.kitsuke.io.BadInputException;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.OptionalInt;
import java.util.Set;

/**
 * Reads a scenario's {@code "steps"} array ({@link Step}). Every fault is a {@link BadInputException}
 * naming the file and the field ({@code scenario.json: steps[2].drag.moves: must be a whole number 1..10000}).
 */
public final class StepReader {
    /** Most mouse events one drag may be split into. */
    public static final int MAX_MOVES = 10_000;
    /** Most iterations one relax step may ask for. */
    public static final int MAX_RELAX = 100_000;
    private static final Set<String> DRAG_FIELDS = Set.of("from", "to", "mode", "moves");
    private static final Set<String> WRAP_FIELDS = Set.of("strokes", "relaxIterations");
    private static final Set<String> STROKE_FIELDS = Set.of("cloth", "body");
    /** Mouse events of a drag that does not say. */
    public static final int DEFAULT_MOVES = 20;

    private final String name;
    private final double scale;

    private StepReader(String name, double scale) {
        this.name = name;
        this.scale = scale;
    }

    /**
     * @param root  the scenario's JSON tree ({@link ScenarioReader#tree})
     * @param name  the scenario file's name, for messages
     * @param scale metres per file unit of the points (the body's units: 1 for metres, 0.01 for cm)
     * @return the steps in order (empty when the scenario has none)
     * @throws BadInputException when a step is malformed
     */
    public static List<Step> read(JsonNode root, String name, double scale) {
        return new StepReader(name, scale).steps(root.get("steps"));
    }

    private List<Step> steps(JsonNode arr) {
        if (arr == null || arr.isNull()) return List.of();
        if (!arr.isArray()) throw bad("steps", "must be an array of steps");
        List<Step> out = new ArrayList<>();
        for (int i = 0; i < arr.size(); i++) {
            String at = "steps[" + i + "]";
            JsonNode s = arr.get(i);
            if (!s.isObject() || s.size() != 1) {
                // a step is one thing done: two kinds in one object would leave their order unsaid
                String has = s.isObject() && s.size() > 1 ? " (it has " + s.size() + ": " + String.join(", ", (Iterable<String>) s::fieldNames)
                        + "; give each a step of its own)" : "";
                throw bad(at, "must be an object with one of " + String.join(", ", Step.KINDS) + has);
            }
            String kind = s.fieldNames().next();
            JsonNode v = s.get(kind);
            String here = at + "." + kind;
            switch (kind) {
                case "pin" -> out.add(new Step.Pin(points(v, here)));
                case "unpin" -> out.add(new Step.Unpin(points(v, here)));
                case "relax" -> out.add(new Step.Relax(count(v, here, 0, MAX_RELAX)));
                case "drag" -> out.add(drag(v, here));
                case "wrap" -> out.add(wrap(v, here));
                default -> throw bad(at + "." + kind, "unknown step (known: " + String.join(", ", Step.KINDS) + ")");
            }
        }
        return List.copyOf(out);
    }

    private Step.Drag drag(JsonNode d, String at) {
        if (!d.isObject()) throw bad(at, "must be an object with from, to, mode and moves");
        known(d, DRAG_FIELDS, at);
        if (!d.has("from")) throw bad(at + ".from", "missing (a point [x, y, z] on the cloth)");
        float[] from = point(d.get("from"), at + ".from");
        if (!d.has("to")) throw bad(at + ".to", "missing (a point [x, y, z] to drag to)");
        float[] to = point(d.get("to"), at + ".to");
        DragMode mode = DragMode.SURFACE;
        if (d.has("mode")) {
            JsonNode m = d.get("mode");
            mode = m.isTextual() ? DragMode.byName(m.asText()) : null;
            if (mode == null) throw bad(at + ".mode", ScenarioReader.shown(m) + " is not one of surface, cloth, vertex, rigid");
        }
        int moves = d.has("moves") ? count(d.get("moves"), at + ".moves", 1, MAX_MOVES) : DEFAULT_MOVES;
        return new Step.Drag(from, to, mode, moves);
    }

    private Step.Wrap wrap(JsonNode w, String at) {
        if (!w.isObject()) throw bad(at, "must be an object with strokes and, optionally, relaxIterations");
        known(w, WRAP_FIELDS, at);
        JsonNode arr = w.get("strokes");
        if (arr == null) throw bad(at + ".strokes", "missing (stroke pairs [{\"cloth\": [[x, y, z], ...], \"body\": [[x, y, z], ...]}, ...])");
        if (!arr.isArray() || arr.isEmpty()) throw bad(at + ".strokes", "needs at least one stroke pair {\"cloth\": [...], \"body\": [...]}");
        List<Step.ClothStroke> strokes = new ArrayList<>();
        for (int k = 0; k < arr.size(); k++) {
            String here = at + ".strokes[" + k + "]";
            JsonNode s = arr.get(k);
            if (!s.isObject()) throw bad(here, "must be an object with cloth and body");
            known(s, STROKE_FIELDS, here);
            strokes.add(new Step.ClothStroke(stroke(s.get("cloth"), here + ".cloth", "on the cloth"), stroke(s.get("body"), here + ".body", "on the body")));
        }
        OptionalInt relax = w.has("relaxIterations") ? OptionalInt.of(count(w.get("relaxIterations"), at + ".relaxIterations", 0, MAX_RELAX))
                : OptionalInt.empty();
        return new Step.Wrap(strokes, relax);
    }

    /** A stroke's points: at least 2, as the scenario's strokes need. */
    private float[] stroke(JsonNode arr, String at, String on) {
        if (arr == null) throw bad(at, "missing (the stroke's points " + on + ", [[x, y, z], ...])");
        if (arr.isArray() && arr.size() < 2) throw bad(at, "needs at least 2 points, has " + arr.size());
        return points(arr, at);
    }

    private void known(JsonNode obj, Set<String> fields, String at) {
        for (Iterator<String> it = obj.fieldNames(); it.hasNext(); ) {
            String f = it.next();
            if (!fields.contains(f)) throw bad(at + "." + f, "unknown field (known: " + String.join(", ", fields.stream().sorted().toList()) + ")");
        }
    }

    private float[] points(JsonNode arr, String at) {
        if (!arr.isArray()) throw bad(at, "needs an array of points [[x, y, z], ...]");
        if (arr.isEmpty()) throw bad(at, "needs at least one point [[x, y, z], ...], has none");
        float[] out = new float[3 * arr.size()];
        for (int p = 0; p < arr.size(); p++) System.arraycopy(point(arr.get(p), at + "[" + p + "]"), 0, out, 3 * p, 3);
        return out;
    }

    private float[] point(JsonNode pt, String at) {
        if (!pt.isArray() || pt.size() != 3) throw bad(at, "needs 3 numbers [x, y, z]");
        float[] out = new float[3];
        for (int k = 0; k < 3; k++) {
            JsonNode c = pt.get(k);
            if (!c.isNumber()) throw bad(at + "[" + k + "]", ScenarioReader.shown(c) + " is not a number");
            if (!Double.isFinite(c.asDouble())) throw bad(at + "[" + k + "]", "is too large");
            out[k] = (float) (c.asDouble() * scale);
        }
        return out;
    }

    private int count(JsonNode n, String at, int min, int max) {
        if (!n.isIntegralNumber() || !n.canConvertToInt() || n.asInt() < min || n.asInt() > max) {
            throw bad(at, "must be a whole number " + min + ".." + max);
        }
        return n.asInt();
    }

    private BadInputException bad(String field, String reason) {
        return new BadInputException(name + ": " + field, reason);
    }
}
