package dev.kitsuke.project;

import com.fasterxml.jackson.core.JsonEncoding;
import com.fasterxml.jackson.core.JsonFactory;
import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.core.StreamWriteConstraints;
import com.fasterxml.jackson.core.util.DefaultIndenter;
import com.fasterxml.jackson.core.util.DefaultPrettyPrinter;
import com.fasterxml.jackson.core.util.Separators;
import java.io.IOException;
import java.io.OutputStream;

/**
 * Writes a project document: fields in the order the writer calls them, objects indented by two
 * spaces with '\n' line ends on every system, arrays on one line, numbers as {@link Float#toString} and
 * {@link Double#toString} write them (the shortest text that reads back to the same bits).
 */
final class JsonOut implements AutoCloseable {
    private static final JsonFactory FACTORY = JsonFactory.builder()
            .streamWriteConstraints(StreamWriteConstraints.builder().maxNestingDepth(64).build())
            .build();

    private final JsonGenerator g;

    JsonOut(OutputStream out) throws IOException {
        g = FACTORY.createGenerator(out, JsonEncoding.UTF8);
        g.disable(JsonGenerator.Feature.AUTO_CLOSE_TARGET);
        DefaultPrettyPrinter pp = new DefaultPrettyPrinter()
                .withSeparators(Separators.createDefaultInstance().withObjectFieldValueSpacing(Separators.Spacing.AFTER));
        pp.indentObjectsWith(new DefaultIndenter("  ", "\n"));
        g.setPrettyPrinter(pp);
    }

    JsonOut begin() throws IOException {
        g.writeStartObject();
        return this;
    }

    JsonOut begin(String name) throws IOException {
        g.writeObjectFieldStart(name);
        return this;
    }

    JsonOut end() throws IOException {
        g.writeEndObject();
        return this;
    }

    JsonOut beginArray(String name) throws IOException {
        g.writeArrayFieldStart(name);
        return this;
    }

    JsonOut endArray() throws IOException {
        g.writeEndArray();
        return this;
    }

    JsonOut field(String name, String v) throws IOException {
        g.writeStringField(name, v);
        return this;
    }

    JsonOut field(String name, boolean v) throws IOException {
        g.writeBooleanField(name, v);
        return this;
    }

    JsonOut field(String name, long v) throws IOException {
        g.writeNumberField(name, v);
        return this;
    }

    JsonOut field(String name, double v) throws IOException {
        g.writeFieldName(name);
        g.writeNumber(text(v));
        return this;
    }

    JsonOut field(String name, float v) throws IOException {
        g.writeFieldName(name);
        g.writeNumber(text(v));
        return this;
    }

    JsonOut field(String name, float[] v) throws IOException {
        g.writeArrayFieldStart(name);
        for (float f : v) g.writeNumber(text(f));
        g.writeEndArray();
        return this;
    }

    JsonOut field(String name, double... v) throws IOException {
        g.writeArrayFieldStart(name);
        for (double d : v) g.writeNumber(text(d));
        g.writeEndArray();
        return this;
    }

    JsonOut field(String name, int[] v) throws IOException {
        g.writeArrayFieldStart(name);
        for (int i : v) g.writeNumber(i);
        g.writeEndArray();
        return this;
    }

    /** An unnamed object in an array. */
    JsonOut item() throws IOException {
        g.writeStartObject();
        return this;
    }

    static String text(float f) {
        if (!Float.isFinite(f)) throw new IllegalArgumentException("cannot write a non-finite number: " + f);
        return Float.toString(f);
    }

    static String text(double d) {
        if (!Double.isFinite(d)) throw new IllegalArgumentException("cannot write a non-finite number: " + d);
        return Double.toString(d);
    }

    /** Ends the document with a line end. */
    void finish() throws IOException {
        g.writeRaw('\n');
        g.flush();
    }

    @Override
    public void close() throws IOException {
        g.close();
    }
}
