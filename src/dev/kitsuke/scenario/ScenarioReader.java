package dev.kitsuke.scenario;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import dev.kitsuke.project.Settings;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.io.JsonFaults;
import dev.kitsuke.wrap.GrowthMode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Iterator;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * Reads a scenario file (JSON, format version 1). Every fault is a {@link BadInputException} that
 * names the file and the field ({@code scenario.json: strokes[1].body[3]: needs 3 numbers}).
 */
public final class ScenarioReader {
    private static final Set<String> FIELDS = Set.of("version", "body", "bodyUnits", "bones", "pattern",
            "unfoldOnFold", "edgeLength", "strokes", "relaxIterations", "growth", "refine", "steps");
    private static final Set<String> STROKE_FIELDS = Set.of("piece", "pattern", "body");
    private static final Set<String> UNITS = Set.of("m", "cm", "mm", "dm", "auto");
    private static final ObjectMapper JSON = JsonMapper.builder()
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .build();

    private final String name;
    private final Path dir;

    private ScenarioReader(Path file) {
        this.name = file.toString();
        Path parent = file.toAbsolutePath().getParent();
        this.dir = parent == null ? Path.of("") : parent;
    }

    /**
     * Reads and checks a scenario. Files it names are resolved but not read.
     *
     * @param file the scenario file
     * @return the scenario with defaults filled in
     * @throws BadInputException when the file is missing, is not JSON, or holds a bad field
     */
    public static Scenario read(Path file) {
        return new ScenarioReader(file).parse(tree(file));
    }

    /**
     * The JSON tree of a scenario file, for readers of fields that later versions add ({@code steps}).
     *
     * @param file the scenario file
     * @return the root node
     * @throws BadInputException when the file is missing or is not JSON
     */
    public static JsonNode tree(Path file) {
        byte[] bytes = FileFaults.readAll(file);
        if (new String(bytes, java.nio.charset.StandardCharsets.UTF_8).isBlank()) {
            throw new BadInputException(file.toString(), "the file is empty (a scenario is a JSON object)");
        }
        try {
            JsonNode root = JSON.readTree(bytes);
            if (root == null || !root.isObject()) {
                String is = root == null || root.isMissingNode() ? "nothing" : root.isArray() ? "an array" : "a " + root.getNodeType().name().toLowerCase(java.util.Locale.ROOT);
                throw new BadInputException(file.toString(), "the top level is " + is + ", not a JSON object");
            }
            return root;
        } catch (JsonProcessingException e) {
            throw JsonFaults.of(file.toString(), e);
        } catch (IOException e) {
            throw FileFaults.reading(file.toString(), e);
        }
    }

    /** The values of "growth": along the body (the default) or flat from the cloth (the paper's, Fig. 8). */
    private static final Map<String, GrowthMode> GROWTH = Map.of("along-body", GrowthMode.ALONG_BODY, "from-cloth",
            GrowthMode.FROM_CLOTH);

    private Scenario parse(JsonNode root) {
        unknownFields(root, FIELDS, "");
        if (root.has("version") && (!root.get("version").isInt() || root.get("version").asInt() != 1)) {
            throw bad("version", "unsupported version " + root.get("version") + " (this Kitsuke reads version 1)");
        }
        Path body = path(root, "body", true);
        String units = text(root, "bodyUnits", "auto");
        if (!UNITS.contains(units)) throw bad("bodyUnits", "'" + units + "' is not one of m, cm, mm, dm, auto");
        String bonesText = text(root, "bones", "auto");
        Path bones = bonesText.equals("auto") ? null : dir.resolve(bonesText);
        Path pattern = path(root, "pattern", true);
        boolean unfold = bool(root, "unfoldOnFold", true);
        double edge = number(root, "edgeLength", 0.01);
        if (!(edge >= Settings.MIN_EDGE && edge <= Settings.MAX_EDGE)) {
            throw bad("edgeLength", edge + " m is outside " + Settings.MIN_EDGE + ".." + Settings.MAX_EDGE + " m");
        }
        int relax = integer(root, "relaxIterations", 200);
        if (relax < 0 || relax > 100_000) throw bad("relaxIterations", relax + " is outside 0..100000");
        String growth = text(root, "growth", "along-body");
        if (!GROWTH.containsKey(growth)) throw bad("growth", "'" + growth + "' is not one of along-body, from-cloth");
        boolean refine = bool(root, "refine", false);
        return new Scenario(Path.of(name), body, units, bones, pattern, unfold, edge, strokes(root), relax, GROWTH.get(growth), refine);
    }

    private List<Scenario.StrokePair> strokes(JsonNode root) {
        JsonNode arr = root.get("strokes");
        if (arr == null || arr.isNull()) return List.of();
        if (!arr.isArray()) throw bad("strokes", "must be an array");
        List<Scenario.StrokePair> out = new ArrayList<>();
        for (int i = 0; i < arr.size(); i++) {
            String at = "strokes[" + i + "]";
            JsonNode s = arr.get(i);
            if (!s.isObject()) throw bad(at, "must be an object with piece, pattern and body");
            unknownFields(s, STROKE_FIELDS, at + ".");
            JsonNode piece = s.get("piece");
            if (piece == null || !(piece.isTextual() || piece.canConvertToInt() && piece.isIntegralNumber())) {
                throw bad(at + ".piece", "needs a piece name or a 0-based index");
            }
            out.add(new Scenario.StrokePair(piece.asText(), points(s, at + ".pattern", 2), points(s, at + ".body", 3)));
        }
        return List.copyOf(out);
    }

    private double[] points(JsonNode stroke, String at, int dim) {
        JsonNode arr = stroke.get(at.substring(at.lastIndexOf('.') + 1));
        if (arr == null || !arr.isArray()) throw bad(at, "needs an array of points");
        if (arr.size() < 2) throw bad(at, "needs at least 2 points, has " + arr.size());
        double[] out = new double[arr.size() * dim];
        for (int p = 0; p < arr.size(); p++) {
            JsonNode pt = arr.get(p);
            if (!pt.isArray() || pt.size() != dim) throw bad(at + "[" + p + "]", "needs " + dim + " numbers");
            for (int k = 0; k < dim; k++) {
                JsonNode c = pt.get(k);
                if (!c.isNumber()) throw bad(at + "[" + p + "][" + k + "]", shown(c) + " is not a number");
                if (!Double.isFinite(c.asDouble())) throw bad(at + "[" + p + "][" + k + "]", "is too large");
                out[p * dim + k] = c.asDouble();
            }
        }
        return out;
    }

    private void unknownFields(JsonNode obj, Set<String> known, String prefix) {
        for (Iterator<String> it = obj.fieldNames(); it.hasNext(); ) {
            String f = it.next();
            if (!known.contains(f)) throw bad(prefix + f, "unknown field (known: " + String.join(", ", known.stream().sorted().toList()) + ")");
        }
    }

    private Path path(JsonNode root, String field, boolean required) {
        JsonNode n = root.get(field);
        if (n == null || n.isNull()) {
            if (required) throw bad(field, "missing (a file path relative to the scenario)");
            return null;
        }
        if (!n.isTextual() || n.asText().isBlank()) throw bad(field, "must be a file path");
        return dir.resolve(n.asText());
    }

    private String text(JsonNode root, String field, String dflt) {
        JsonNode n = root.get(field);
        if (n == null || n.isNull()) return dflt;
        if (!n.isTextual()) throw bad(field, "must be a string");
        return n.asText();
    }

    private boolean bool(JsonNode root, String field, boolean dflt) {
        JsonNode n = root.get(field);
        if (n == null || n.isNull()) return dflt;
        if (!n.isBoolean()) throw bad(field, "must be true or false");
        return n.asBoolean();
    }

    private double number(JsonNode root, String field, double dflt) {
        JsonNode n = root.get(field);
        if (n == null || n.isNull()) return dflt;
        if (!n.isNumber()) throw bad(field, "must be a number");
        return n.asDouble();
    }

    private int integer(JsonNode root, String field, int dflt) {
        JsonNode n = root.get(field);
        if (n == null || n.isNull()) return dflt;
        if (!n.isIntegralNumber() || !n.canConvertToInt()) throw bad(field, "must be a whole number");
        return n.asInt();
    }

    private BadInputException bad(String field, String reason) {
        return new BadInputException(name + ": " + field, reason);
    }

    /**
     * @param value a value of the scenario
     * @return it as the messages quote it: text in single quotes ('fly'), anything else as JSON ([1, 2], null)
     */
    static String shown(JsonNode value) {
        return value.isTextual() ? "'" + value.asText() + "'" : value.toString();
    }
}
