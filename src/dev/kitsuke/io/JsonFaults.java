package dev.kitsuke.io;

import com.fasterxml.jackson.core.JsonLocation;
import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.JsonStreamContext;
import com.fasterxml.jackson.core.io.ContentReference;
import com.fasterxml.jackson.core.io.JsonEOFException;
import java.util.Locale;
import java.util.regex.Matcher;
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
    /** Jackson's name for a control character, such as {@code (CTRL-CHAR, code 10)}, in its own parentheses or doubled ones. */
    private static final Pattern CONTROL = Pattern.compile("\\(?\\(CTRL-CHAR, code (\\d+)\\)\\)?");
    /** A control character in a string or a field name: {@code Illegal unquoted character (...): has to be escaped ... in string value}. */
    private static final Pattern UNESCAPED = Pattern.compile("(?i)illegal unquoted character \\(?\\(CTRL-CHAR, code (\\d+)\\)\\)?: has to be escaped"
            + " using backslash to be included in (string value|name)");
    /** A control character between values: {@code Illegal character (...): only regular white space (\r, \n, \t) is allowed between tokens}. */
    private static final Pattern BETWEEN = Pattern.compile("(?i)illegal character \\(?\\(CTRL-CHAR, code (\\d+)\\)\\)?: only regular white space"
            + " \\(\\\\r, \\\\n, \\\\t\\) is allowed between tokens");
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

    /**
     * Jackson's control characters in words: {@code a line break inside a string, where it must be written as \n},
     * {@code control character U+0001 between values, where only spaces, tabs and line breaks may stand}, and any
     * other {@code (CTRL-CHAR, code 9)} as {@code (a tab)}.
     */
    static String controls(String message) {
        Matcher u = UNESCAPED.matcher(message);
        if (u.find()) {
            int c = Integer.parseInt(u.group(1));
            String in = u.group(2).equalsIgnoreCase("name") ? "a field name" : "a string";
            return message.substring(0, u.start()) + controlName(c) + " inside " + in + ", where it must be written as " + escape(c)
                    + message.substring(u.end());
        }
        Matcher b = BETWEEN.matcher(message);
        if (b.find()) {
            return message.substring(0, b.start()) + controlName(Integer.parseInt(b.group(1)))
                    + " between values, where only spaces, tabs and line breaks may stand" + message.substring(b.end());
        }
        return CONTROL.matcher(message).replaceAll(r -> "(" + controlName(Integer.parseInt(r.group(1))) + ")");
    }

    /** @return what a user calls the character: {@code a tab}, {@code a line break}, {@code control character U+0001} */
    static String controlName(int c) {
        return switch (c) {
            case '\t' -> "a tab";
            case '\n' -> "a line break";
            case '\r' -> "a carriage return";
            default -> String.format(Locale.ROOT, "control character U+%04X", c);
        };
    }

    /** @return how JSON writes the character inside a string */
    private static String escape(int c) {
        return switch (c) {
            case '\t' -> "\\t";
            case '\n' -> "\\n";
            case '\r' -> "\\r";
            case '\b' -> "\\b";
            case '\f' -> "\\f";
            default -> String.format(Locale.ROOT, "\\u%04X", c);
        };
    }

    /** Jackson's message without locations and character codes, on one line, starting in lower case. */
    static String plain(String message) {
        if (message == null || message.isBlank()) return "not valid JSON";
        if (message.startsWith("Trailing token")) return "more after the end of the document";
        String m = controls(NESTED_LOCATION.matcher(message).replaceAll(""));
        m = CHAR_CODE.matcher(m).replaceAll("");
        m = FEATURE_ADVICE.matcher(m).replaceAll("");
        m = m.replaceAll("\\s+", " ").strip();
        return "not valid JSON: " + m.substring(0, 1).toLowerCase(Locale.ROOT) + m.substring(1);
    }
}
