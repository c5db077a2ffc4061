package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Stroke2D;
import dev.kitsuke.scenario.ScenarioInputs;
import dev.kitsuke.scenario.ScenarioReader;
import dev.kitsuke.scenario.ScenarioRunner;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The GarmentCode shirt of {@code ../shared} on the default body, with strokes on its two front torso
 * panels only, dresses twisted, and the hint names the pieces without a stroke; a garment that went on
 * well, or one with every piece stroked, gets none.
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
    void aBadlyStretchedShirtWithUnstrokedPiecesNamesThemMostStrainedFirst() throws IOException {
        Pattern[] p = new Pattern[1];
        // left_ftorso and right_ftorso: six pieces reached only through seams
        WrapResult r = wrap(new int[] {0, 1}, p);
        int np = p[0].pieces().size();
        double[] worst = UnstrokedPieceCheck.worstStrain(r, np, new double[np]);
        assertThat(Arrays.stream(worst).max().orElse(-1)).isEqualTo(r.quality().edgeStrainMax()).isGreaterThan(UnstrokedPieceCheck.TWISTED_STRAIN);
        String hint = UnstrokedPieceCheck.hint(p[0], r);
        assertThat(hint).startsWith(String.format(Locale.ROOT, "strain up to %.0f %% with 6 pieces reached only through seams, without a stroke: ",
                100 * r.quality().edgeStrainMax())).contains(" and 2 more; ").endsWith("draw a stroke on each and its partner on the body");
        assertThat(hint).doesNotContain("'left_ftorso'").doesNotContain("'right_ftorso'");
        // the four named are the most strained of the six
        double named = Double.POSITIVE_INFINITY, left = 0;
        for (int k = 0; k < np; k++) {
            String name = "'" + p[0].pieces().get(k).name() + "'";
            if (name.contains("_ftorso")) continue;
            if (hint.contains(name)) named = Math.min(named, worst[k]);
            else left = Math.max(left, worst[k]);
        }
        assertThat(named).isGreaterThanOrEqualTo(left);
    }

    @Test
    void aWellDressedGarmentWithUnstrokedPiecesOrOneWithEveryPieceStrokedGetsNoHint() {
        Body body = BodyLoader.loadDefault(new ArrayList<>());
        DefaultScene scene = DefaultScene.create();
        // the default T-shirt by its centre front and back alone: its sleeves, reached through seams, go on well
        Pattern two = scene.pattern().withStrokes(scene.pattern().strokes().subList(0, 2));
        WrapResult r = Wrapper.wrap(WrapRequest.of(body, BoneSet.none(), two, scene.bodyStrokes().subList(0, 2), 0.02)
                .withRelaxIterations(20), WrapListener.NONE);
        assertThat(r.quality().edgeStrainMax()).isLessThan(UnstrokedPieceCheck.TWISTED_STRAIN);
        assertThat(UnstrokedPieceCheck.hint(two, r)).isNull();
        // every piece stroked: nothing to name, however stretched
        assertThat(UnstrokedPieceCheck.hint(two.withStrokes(List.of(two.strokes().get(0), two.strokes().get(1),
                new Stroke2D(2, new float[] {0, 0, 0, 0.1f}, 3), new Stroke2D(3, new float[] {0, 0, 0, 0.1f}, 4))), stretched(r))).isNull();
        assertThat(UnstrokedPieceCheck.hint(two, stretched(r))).startsWith("strain up to ")
                .contains(" % with 2 pieces reached only through seams, without a stroke: ").contains("'left sleeve'").contains("'right sleeve'");
    }

    /** The garment with its first vertex moved far off: one edge strained past the threshold. */
    private static WrapResult stretched(WrapResult r) {
        dev.kitsuke.cloth.ClothState s = r.state().copy();
        int a = r.model().edges[0], b = r.model().edges[1];
        // move a away from b along the edge: the edge doubles in length
        for (int k = 0; k < 3; k++) s.pos[3 * a + k] += s.pos[3 * a + k] - s.pos[3 * b + k];
        return new WrapResult(r.mesh(), r.model(), s, r.quality(), 0);
    }
}
