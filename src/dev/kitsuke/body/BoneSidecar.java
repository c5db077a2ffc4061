package dev.kitsuke.body;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.json.JsonMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import dev.kitsuke.io.AtomicFiles;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.io.JsonFaults;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.Iterator;
import java.util.List;
import java.util.Set;

/**
 * The bones sidecar file, {@code <body>.bones.json} beside the body's OBJ:
 * <pre>
 * {"bones": [{"name": "spine", "a": [0, 0.95, -0.02], "b": [0, 1.42, -0.03], "radius": 0.07}, ...]}
 * </pre>
 * Ends and radius in metres, in the body file's frame. Every fault names the file and the field.
 */
final class BoneSidecar {
    private static final Set<String> FIELDS = Set.of("bones");
    private static final Set<String> BONE_FIELDS = Set.of("name", "a", "b", "radius");
    private static final ObjectMapper JSON = JsonMapper.builder()
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .enable(SerializationFeature.INDENT_OUTPUT)
            .build();

    private BoneSidecar() {
    }

    /**
     * The sidecar path for a body file: {@code name.obj} gives {@code name.bones.json}.
     *
     * @param bodyFile the body's OBJ
     * @return the sidecar beside it
     */
    static Path beside(Path bodyFile) {
        String n = bodyFile.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return bodyFile.resolveSibling((dot > 0 ? n.substring(0, dot) : n) + ".bones.json");
    }

    static BoneSet read(Path file) {
        String name = file.toString();
        JsonNode root;
        try {
            root = JSON.readTree(FileFaults.readAll(file));
        } catch (JsonProcessingException e) {
            throw JsonFaults.of(name, e);
        } catch (IOException e) {
            throw FileFaults.reading(name, e);
        }
        if (root == null || !root.isObject()) throw new BadInputException(name, "not a JSON object with a \"bones\" array");
        known(name, root, "", FIELDS);
        JsonNode arr = root.get("bones");
        if (arr == null || !arr.isArray()) throw bad(name, "bones", "missing or not an array");
        List<Bone> bones = new ArrayList<>();
        Set<String> names = new HashSet<>();
        for (int i = 0; i < arr.size(); i++) {
            String at = "bones[" + i + "]";
            JsonNode b = arr.get(i);
            if (!b.isObject()) throw bad(name, at, "must be an object with name, a, b and radius");
            known(name, b, at + ".", BONE_FIELDS);
            JsonNode n = b.get("name");
            if (n == null || !n.isTextual() || n.asText().isBlank()) throw bad(name, at + ".name", "missing or not a string");
            if (!names.add(n.asText())) throw bad(name, at + ".name", "'" + n.asText() + "' appears twice");
            float[] a = point(name, b, at + ".a", "a"), e = point(name, b, at + ".b", "b");
            JsonNode r = b.get("radius");
            if (r == null || !r.isNumber()) throw bad(name, at + ".radius", "missing or not a number");
            double radius = r.asDouble();
            if (!(radius > 0 && radius <= 1)) throw bad(name, at + ".radius", radius + " m is outside (0, 1] m");
            bones.add(new Bone(n.asText(), a[0], a[1], a[2], e[0], e[1], e[2], (float) radius));
        }
        return new BoneSet(bones);
    }

    private static float[] point(String file, JsonNode bone, String at, String field) {
        JsonNode p = bone.get(field);
        if (p == null || !p.isArray() || p.size() != 3) throw bad(file, at, "needs 3 numbers (x, y, z in metres)");
        float[] xyz = new float[3];
        for (int k = 0; k < 3; k++) {
            JsonNode c = p.get(k);
            if (!c.isNumber() || !Double.isFinite(c.asDouble()) || !Float.isFinite((float) c.asDouble())) {
                throw bad(file, at + "[" + k + "]", "is not a finite number");
            }
            xyz[k] = (float) c.asDouble();
        }
        return xyz;
    }

    private static void known(String file, JsonNode node, String prefix, Set<String> fields) {
        for (Iterator<String> it = node.fieldNames(); it.hasNext(); ) {
            String f = it.next();
            if (!fields.contains(f)) {
                throw bad(file, prefix + f, "unknown field (known: " + String.join(", ", fields.stream().sorted().toList()) + ")");
            }
        }
    }

    private static BadInputException bad(String file, String field, String reason) {
        return new BadInputException(file, field + ": " + reason);
    }

    static void write(BoneSet set, Path file) throws IOException {
        ObjectNode root = JSON.createObjectNode();
        ArrayNode arr = root.putArray("bones");
        for (Bone b : set.bones()) {
            ObjectNode o = arr.addObject();
            o.put("name", b.name());
            o.putArray("a").add(round(b.ax())).add(round(b.ay())).add(round(b.az()));
            o.putArray("b").add(round(b.bx())).add(round(b.by())).add(round(b.bz()));
            o.put("radius", round(b.radius()));
        }
        byte[] bytes = JSON.writeValueAsBytes(root);
        AtomicFiles.write(file, out -> {
            out.write(bytes);
            out.write('\n');
        });
    }

    /** Tenths of a millimetre: readable files, and far below the bones' tolerance. */
    private static double round(float x) {
        return Math.round(x * 1e4) / 1e4;
    }
}
