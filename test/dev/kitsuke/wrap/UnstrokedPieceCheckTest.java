package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Stroke2D;
import dev.kitsuke.scenario.ScenarioInputs;
import dev.kitsuke.scenario.ScenarioReader;
import dev.kitsuke.scenario.ScenarioRunner;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The GarmentCode shirt of {@code ../shared} on the default body, with strokes on its two front torso
 * panels only, dresses twisted; the hint names the unstroked pieces that are badly stretched. With every
 * panel stroked there is none.
 */
class UnstrokedPieceCheckTest {
    private static final Path SHARED = Path.of(System.getProperty("user.dir")).resolve("../shared").normalize();
    private static final Path FIXTURE = Path.of(System.getProperty("user.dir")).resolve("test/dev/kitsuke/scenario/apose-garmentcode.json");

    @TempDir
    Path dir;

    /** The shared scenario with only the strokes given (indices into its strokes), 100 relaxation iterations. */
    private WrapResult wrap(int[] keep, Pattern[] patternDest) throws IOException {
        Assumptions.assumeTrue(Files.isDirectory(SHARED.resolve("patterns")), "no ../shared");
        ObjectMapper json = new ObjectMapper();
        ObjectNode s = (ObjectNode) json.readTree(Files.readString(FIXTURE).replace("@shared/", SHARED + "/"));
        ArrayNode all = (ArrayNode) s.get("strokes"), kept = json.createArrayNode();
        for (int k : keep) kept.add(all.get(k));
        s.set("strokes", kept);
        s.put("relaxIterations", 100);
        Path file = Files.writeString(dir.resolve("s.json"), json.writeValueAsString(s));
        ScenarioInputs in = ScenarioRunner.load(ScenarioReader.read(file));
        patternDest[0] = in.request().pattern();
        return ScenarioRunner.wrap(in, WrapListener.NONE);
    }

    @Test
    void unstrokedPiecesReachedOnlyThroughSeamsThatDressBadlyStretchedAreNamed() throws IOException {
        Pattern[] p = new Pattern[1];
        // left_ftorso and right_ftorso
        WrapResult r = wrap(new int[] {0, 1}, p);
        int np = p[0].pieces().size();
        double[] worst = UnstrokedPieceCheck.worstStrain(r, np, new double[np]);
        String hint = UnstrokedPieceCheck.hint(p[0], r);
        assertThat(hint).isNotNull().contains("without a stroke dressed far more stretched than the stroked ones")
                .endsWith("reached only through seams, they may have gone on twisted; draw a stroke on each and its partner on the body");
        double onStroked = 0;
        for (Stroke2D st : p[0].strokes()) onStroked = Math.max(onStroked, worst[st.piece()]);
        int named = 0;
        for (int k = 0; k < np; k++) {
            int piece = k;
            boolean stroked = p[0].strokes().stream().mapToInt(Stroke2D::piece).anyMatch(s -> s == piece);
            String name = "'" + p[0].pieces().get(k).name() + "'";
            // named when it has no stroke and is strained past the threshold and twice the stroked pieces (at most 4 by name)
            if (!stroked && worst[k] > UnstrokedPieceCheck.TWISTED_STRAIN && worst[k] > UnstrokedPieceCheck.TIMES_STROKED * onStroked) named++;
            else assertThat(hint).doesNotContain(name);
        }
        assertThat(named).isGreaterThanOrEqualTo(2);
        assertThat(hint).startsWith(named + " pieces without a stroke");
        assertThat(Arrays.stream(worst).max().orElse(-1)).isEqualTo(r.quality().edgeStrainMax());
    }

    @Test
    void aShirtWithEveryTorsoPanelStrokedGetsNoHintThoughItsSleevesAreStrained() throws IOException {
        Pattern[] p = new Pattern[1];
        WrapResult r = wrap(new int[] {0, 1, 2, 3}, p);
        assertThat(UnstrokedPieceCheck.hint(p[0], r)).isNull();
        int np = p[0].pieces().size();
        // not relaxed enough after 100 iterations: unstroked sleeves past the threshold, but the stroked panels as strained
        double[] worst = UnstrokedPieceCheck.worstStrain(r, np, new double[np]);
        double unstroked = 0;
        for (int k = 0; k < np; k++) {
            int piece = k;
            if (p[0].strokes().stream().noneMatch(s -> s.piece() == piece)) unstroked = Math.max(unstroked, worst[k]);
        }
        assertThat(unstroked).isGreaterThan(UnstrokedPieceCheck.TWISTED_STRAIN);
        assertThat(Arrays.stream(worst).max().orElse(-1)).isEqualTo(r.quality().edgeStrainMax());
    }
}
