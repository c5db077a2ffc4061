package dev.kitsuke.io;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Jackson's failures as one line in words, with the file, line and column. */
class JsonFaultsTest {
    private static String message(String json) {
        try {
            new ObjectMapper().readTree(json);
        } catch (JsonProcessingException e) {
            return JsonFaults.of("f.json", e).getMessage();
        }
        throw new AssertionError("valid JSON: " + json);
    }

    @Test
    void truncatedObjectIsPlacedWhereItStarts() {
        assertThat(message("{\"pattern\": {\"panels\": {\n"))
                .isEqualTo("f.json: line 1, column 24: the JSON ends before the object that starts there is closed");
        assertThat(message("{\"a\": [1,\n 2")).isEqualTo("f.json: line 1, column 7: the JSON ends before the array that starts there is closed");
    }

    @Test
    void otherFaultsKeepJacksonsReasonWithoutItsInternals() {
        String m = message("{\"a\": 1,, }");
        assertThat(m).startsWith("f.json: line 1, column 9: not valid JSON: unexpected character (',')")
                .doesNotContain("Source").doesNotContain("code 44").doesNotContain("\n");
        assertThat(message("{\"a\": \"abc")).isEqualTo("f.json: line 1, column 11: the JSON ends inside a string that is not closed");
    }

    @Test
    void jacksonsFeatureAdviceIsLeftOut() {
        assertThat(message("{\"a\": NaN}")).isEqualTo("f.json: line 1, column 10: not valid JSON: non-standard token 'NaN'");
        assertThat(JsonFaults.plain("Trailing token (of type START_OBJECT) found after value (bound as `com.fasterxml.jackson.databind.JsonNode`): "
                + "not allowed as per `DeserializationFeature.FAIL_ON_TRAILING_TOKENS`")).isEqualTo("more after the end of the document");
    }

    @Test
    void nestedLocationsAreRemovedFromAnyMessage() {
        assertThat(JsonFaults.plain("Unexpected end-of-input: expected close marker for Object (start marker at [Source: REDACTED "
                + "(`StreamReadFeature.INCLUDE_SOURCE_IN_LOCATION` disabled); line: 1, column: 24])"))
                .isEqualTo("not valid JSON: unexpected end-of-input: expected close marker for Object");
    }

    @Test
    void controlCharactersAreNamedInWordsWithHowToWriteThem() {
        assertThat(message("{\"name\": \"left\nsleeve\"}"))
                .isEqualTo("f.json: line 1, column 15: not valid JSON: a line break inside a string, where it must be written as \\n");
        assertThat(message("{\"name\": \"left\tsleeve\"}"))
                .isEqualTo("f.json: line 1, column 15: not valid JSON: a tab inside a string, where it must be written as \\t");
        assertThat(message("{\"na\u0002me\": 1}"))
                .isEqualTo("f.json: line 1, column 5: not valid JSON: control character U+0002 inside a field name, where it must be written as \\u0002");
        assertThat(message("{\"a\":\u0001 1}"))
                .isEqualTo("f.json: line 1, column 7: not valid JSON: control character U+0001 between values, where only spaces, tabs and line breaks may stand");
        // any other message naming one: the name in place of Jackson's code
        assertThat(message("{\"a\": -\u0001}")).contains("unexpected character (control character U+0001) in numeric value")
                .doesNotContain("CTRL-CHAR").doesNotContain("code 1");
    }

    @Test
    void aFileWithARawLineBreakInAStringSaysSo(@TempDir Path dir) throws IOException {
        Path f = Files.write(dir.resolve("shirt.json"), "{\"panels\": {\"front\": {\"name\": \"fr\nont\"}}}".getBytes(StandardCharsets.UTF_8));
        try {
            new ObjectMapper().readTree(f.toFile());
            throw new AssertionError("read a string with a raw line break");
        } catch (JsonProcessingException e) {
            assertThat(JsonFaults.of("shirt.json", e).getMessage())
                    .isEqualTo("shirt.json: line 1, column 34: not valid JSON: a line break inside a string, where it must be written as \\n");
        }
    }
}
