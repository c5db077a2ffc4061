package dev.kitsuke.project;

import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonToken;
import com.fasterxml.jackson.core.StreamReadConstraints;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import com.fasterxml.jackson.databind.node.POJONode;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.io.JsonFaults;
import java.io.IOException;
import java.util.Iterator;
import java.util.Set;
import java.util.TreeSet;

/**
 * Reads a project document into a tree whose numbers keep their text, so a float reads back with the
 * bits it was written with ({@code -0.0} included, which a decimal would lose), and fetches typed
 * values from it; every fault is a {@link BadInputException} naming the file and the field's path.
 */
final class JsonIn {
    /** A number as written in the file. */
    record Num(String text) {
    }

    private static final JsonFactory FACTORY = JsonFactory.builder()
            .streamReadConstraints(StreamReadConstraints.builder().maxStringLength(Integer.MAX_VALUE).build())
            .build();

    private final String file;

    JsonIn(String file) {
        this.file = file;
    }

    /** Parses a whole document (one value, nothing after it). */
    JsonNode parse(byte[] bytes) {
        try (JsonParser p = FACTORY.createParser(bytes)) {
            JsonToken t = p.nextToken();
            if (t == null) throw new BadInputException(file, "empty file");
            JsonNode root = value(p, t);
            if (p.nextToken() != null) throw at(p.currentLocation(), "more after the end of the document");
            return root;
        } catch (JsonProcessingException e) {
            throw JsonFaults.of(file, e);
        } catch (IOException e) {
            throw FileFaults.reading(file, e);
        }
    }

    private BadInputException at(JsonLocation loc, String reason) {
        return new BadInputException(JsonFaults.where(file, loc), reason);
    }

    private JsonNode value(JsonParser p, JsonToken t) throws IOException {
        JsonNodeFactory f = JsonNodeFactory.instance;
        switch (t) {
            case START_OBJECT: {
                ObjectNode o = f.objectNode();
                for (JsonToken k = p.nextToken(); k != JsonToken.END_OBJECT; k = p.nextToken()) {
                    String name = p.currentName();
                    if (o.has(name)) throw at(p.currentLocation(), "field \"" + name + "\" appears twice");
                    o.set(name, value(p, p.nextToken()));
                }
                return o;
            }
            case START_ARRAY: {
                ArrayNode a = f.arrayNode();
                for (JsonToken k = p.nextToken(); k != JsonToken.END_ARRAY; k = p.nextToken()) a.add(value(p, k));
                return a;
            }
            case VALUE_NUMBER_INT:
            case VALUE_NUMBER_FLOAT:
                return f.pojoNode(new Num(p.getText()));
            case VALUE_STRING:
                return f.textNode(p.getText());
            case VALUE_TRUE:
                return f.booleanNode(true);
            case VALUE_FALSE:
                return f.booleanNode(false);
            case VALUE_NULL:
                return f.nullNode();
            default:
                throw at(p.currentLocation(), "unexpected " + t);
        }
    }

    /** A fault at a field. */
    BadInputException bad(String path, String reason) {
        return new BadInputException(file, path + ": " + reason);
    }

    /** The object at path, refusing fields it does not know. */
    JsonNode object(JsonNode n, String path, Set<String> known) {
        if (n == null || !n.isObject()) throw bad(path, "missing or not an object");
        for (Iterator<String> it = n.fieldNames(); it.hasNext(); ) {
            String k = it.next();
            if (!known.contains(k)) throw bad(join(path, k), "unknown field (known: " + String.join(", ", new TreeSet<>(known)) + ")");
        }
        return n;
    }

    static String join(String path, String field) {
        return path.isEmpty() ? field : path + "." + field;
    }

    JsonNode array(JsonNode n, String path) {
        if (n == null || !n.isArray()) throw bad(path, "missing or not an array");
        return n;
    }

    private String num(JsonNode n, String path) {
        if (n instanceof POJONode pn && pn.getPojo() instanceof Num num) return num.text();
        throw bad(path, n == null ? "missing" : "not a number");
    }

    double dbl(JsonNode n, String path) {
        double v = Double.parseDouble(num(n, path));
        if (!Double.isFinite(v)) throw bad(path, "not a finite number");
        return v;
    }

    float flt(JsonNode n, String path) {
        float v = Float.parseFloat(num(n, path));
        if (!Float.isFinite(v)) throw bad(path, "not a finite number (or too large for a float)");
        return v;
    }

    long lng(JsonNode n, String path) {
        try {
            return Long.parseLong(num(n, path));
        } catch (NumberFormatException e) {
            throw bad(path, "not a whole number");
        }
    }

    int integer(JsonNode n, String path) {
        long v = lng(n, path);
        if (v != (int) v) throw bad(path, v + " is out of range");
        return (int) v;
    }

    boolean bool(JsonNode n, String path) {
        if (n == null || !n.isBoolean()) throw bad(path, n == null ? "missing" : "not true or false");
        return n.booleanValue();
    }

    String text(JsonNode n, String path) {
        if (n == null || !n.isTextual()) throw bad(path, n == null ? "missing" : "not a string");
        return n.textValue();
    }

    float[] floats(JsonNode n, String path) {
        array(n, path);
        float[] out = new float[n.size()];
        for (int i = 0; i < out.length; i++) out[i] = flt(n.get(i), path + "[" + i + "]");
        return out;
    }

    double[] doubles(JsonNode n, String path) {
        array(n, path);
        double[] out = new double[n.size()];
        for (int i = 0; i < out.length; i++) out[i] = dbl(n.get(i), path + "[" + i + "]");
        return out;
    }

    int[] ints(JsonNode n, String path) {
        array(n, path);
        int[] out = new int[n.size()];
        for (int i = 0; i < out.length; i++) out[i] = integer(n.get(i), path + "[" + i + "]");
        return out;
    }

    /** An array of exactly {@code size} doubles. */
    double[] doubles(JsonNode n, String path, int size) {
        double[] d = doubles(n, path);
        if (d.length != size) throw bad(path, "needs " + size + " numbers, has " + d.length);
        return d;
    }

    /** An array of exactly {@code size} floats. */
    float[] floats(JsonNode n, String path, int size) {
        float[] d = floats(n, path);
        if (d.length != size) throw bad(path, "needs " + size + " numbers, has " + d.length);
        return d;
    }
}
