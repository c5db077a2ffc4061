package dev.kitsuke.io;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonStreamContext;
import com.fasterxml.jackson.core.io.ContentReference;
import com.fasterxml.jackson.core.io.JsonEOFException;
import java.util.Locale;
import java.util.regex.Pattern;

/**
 * Turns Jackson's report of damaged JSON into one line a user can act on:
 * {@code trunc.json: line 1, column 24: the JSON ends before the object that starts there is closed}.
 * Jackson's own messages carry its internals (source descriptions, feature names); only the reason is kept.
 */
public final class JsonFaults {
    /** Jackson's nested location text, such as {@code (start marker at [Source: ...; line: 1, column: 24])}. */
    private static final Pattern NESTED_LOCATION = Pattern.compile("\\s*\\((start marker )?at \\[Source:.*?\\]\\)|\\s*\\[Source:.*?\\]",
            Pattern.DOTALL);
    private static final Pattern CHAR_CODE = Pattern.compile(" \\(code \\d+\\)");
    /** Jackson's advice to turn on one of its features, such as {@code : enable `JsonReadFeature.X` to allow}. */
    private static final Pattern FEATURE_ADVICE = Pattern.compile("[:;,]?\\s*\\(?(enable|set|bound as)\\b[^`]*`[^`]*`.*$", Pattern.DOTALL);

    private JsonFaults() {
    }

    /**
     * @param file the file, as the user named it
     * @param e    Jackson's failure
     * @return the fault, placed at a line and column of the file where Jackson knows one
     */
    public static BadInputException of(String file, JsonProcessingException e) {
        JsonLocation at = e.getLocation();
        String message = e.getOriginalMessage() == null ? "" : e.getOriginalMessage();
        String reason;
        JsonStreamContext open = e.getProcessor() instanceof JsonParser p ? p.getParsingContext() : null;
        if (!(e instanceof JsonEOFException) && !message.contains("end-of-input")) {
            reason = plain(message);
        } else if (message.contains("quote") || message.contains("field name")) {
            reason = "the JSON ends inside a string that is not closed";
        } else if (open != null && (open.inObject() || open.inArray())) {
            // the end of the file says little; where the unclosed object or array starts says more
            at = open.startLocation(ContentReference.unknown());
            reason = "the JSON ends before the " + (open.inObject() ? "object" : "array") + " that starts there is closed";
        } else {
            reason = "the JSON ends in the middle of a value";
        }
        return new BadInputException(where(file, at), reason);
    }

    /**
     * @param file the file, as the user named it
     * @param at   a place in it, or null
     * @return {@code file: line L, column C}, or the file alone when the place is unknown
     */
    public static String where(String file, JsonLocation at) {
        if (at == null || at.getLineNr() < 1) return file;
        return file + ": line " + at.getLineNr() + (at.getColumnNr() > 0 ? ", column " + at.getColumnNr() : "");
    }

    /** Jackson's message without locations and character codes, on one line, starting in lower case. */
    static String plain(String message) {
        if (message == null || message.isBlank()) return "not valid JSON";
        if (message.startsWith("Trailing token")) return "more after the end of the document";
        String m = CHAR_CODE.matcher(NESTED_LOCATION.matcher(message).replaceAll("")).replaceAll("");
        m = FEATURE_ADVICE.matcher(m).replaceAll("");
        m = m.replaceAll("\\s+", " ").strip();
        return "not valid JSON: " + m.substring(0, 1).toLowerCase(Locale.ROOT) + m.substring(1);
    }
}
