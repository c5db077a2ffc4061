package dev.kitsuke.pattern.io;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.DefaultPatterns;
import dev.kitsuke.pattern.Pattern;
import java.nio.charset.StandardCharsets;
import java.util.Random;
import java.util.function.Function;
import org.junit.jupiter.api.Test;

/** Damaged files give a BadInputException or a pattern, never another exception. */
class ReaderRobustnessTest {
    private static final String SVG = SvgPatternWriter.toSvg(DefaultPatterns.tshirt());
    private static final String GC = "{\"pattern\": {\"panels\": {\"a\": {\"translation\": [0, 100, 10], \"rotation\": [0, 0, 0],"
            + " \"vertices\": [[0,0],[40,0],[40,30],[0,30]], \"edges\": [{\"endpoints\":[0,1]},{\"endpoints\":[1,2],"
            + " \"curvature\": {\"type\": \"circle\", \"params\": [30, 0, 1]}},{\"endpoints\":[2,3], \"curvature\": {\"type\": \"cubic\","
            + " \"params\": [[0.3, 0.1],[0.6, -0.1]]}},{\"endpoints\":[3,0]}]}, \"b\": {\"vertices\": [[0,0],[40,0],[40,30],[0,30]],"
            + " \"edges\": [{\"endpoints\":[0,1]},{\"endpoints\":[1,2]},{\"endpoints\":[2,3]},{\"endpoints\":[3,0]}]}},"
            + " \"stitches\": [[{\"panel\":\"a\",\"edge\":0},{\"panel\":\"b\",\"edge\":2}]]}, \"properties\": {\"units_in_meter\": 100}}";
    private static final String[] JUNK = {"", "-", "0", "1e999", "NaN", "\"", "<", ">", "]", "}", ",", "z", "M", "-1e-300", "99999"};

    private static void mutateAndRead(String doc, Function<byte[], Pattern> reader, long seed) {
        Random r = new Random(seed);
        int bad = 0;
        for (int k = 0; k < 300; k++) {
            StringBuilder s = new StringBuilder(doc);
            int edits = 1 + r.nextInt(3);
            for (int e = 0; e < edits; e++) {
                int at = r.nextInt(s.length());
                int len = Math.min(s.length() - at, r.nextInt(6));
                s.replace(at, at + len, JUNK[r.nextInt(JUNK.length)]);
            }
            try {
                Pattern p = reader.apply(s.toString().getBytes(StandardCharsets.UTF_8));
                assertThat(p.pieces()).isNotEmpty();
            } catch (BadInputException expected) {
                assertThat(expected.getMessage()).doesNotContain("\n");
                bad++;
            }
        }
        assertThat(bad).isPositive();
    }

    @Test
    void damagedSvgIsBadInputOrStillAPattern() {
        mutateAndRead(SVG, b -> SvgPatternReader.read(b, "t.svg", SvgPatternReader.Options.DEFAULT), 1);
    }

    @Test
    void damagedGarmentCodeIsBadInputOrStillAPattern() {
        mutateAndRead(GC, b -> GarmentCodeReader.read(b, "s.json"), 2);
    }
}
