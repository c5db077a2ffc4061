package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatCode;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Stroke2D;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CancellationException;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;

class WrapperTest {
    private static Body body;
    private static DefaultScene scene;

    @BeforeAll
    static void load() {
        body = BodyLoader.loadDefault(new ArrayList<>());
        scene = DefaultScene.create();
    }

    private static WrapRequest request(Pattern pattern, List<float[]> strokes) {
        return WrapRequest.of(body, BoneSet.none(), pattern, strokes, 0.02).withRelaxIterations(20);
    }

    @Test
    void theDefaultTshirtWrapsWithEveryVertexPlacedOutsideTheBodyAndNoNaN() {
        List<String> phases = new ArrayList<>();
        WrapResult r = Wrapper.wrap(request(scene.pattern(), scene.bodyStrokes()), (phase, f, pos, placed) -> {
            if (phases.isEmpty() || !phases.get(phases.size() - 1).equals(phase)) phases.add(phase);
            return true;
        });
        // then the finishing steps: the knots smoothed (when there are any), the creases mended, the strain
        // settled (when an edge is still beyond the settling bound)
        assertThat(phases.subList(0, 3)).containsExactly("placing", "growing", "relaxing");
        assertThat(phases.subList(3, phases.size())).isSubsetOf("smoothing knots", "mending creases", "settling").contains("mending creases");
        assertThat(phases.get(phases.size() - 1)).isIn("mending creases", "settling");
        assertThat(r.quality().nanVertices()).isZero();
        assertThat(r.quality().penetratingVertices()).isZero();
        assertThat(r.model().vertexCount).isEqualTo(r.mesh().vertexCount());
        float[] bounds = new float[6];
        float[] p = r.state().pos;
        for (int v = 0; v < r.model().vertexCount; v++) {
            // on the torso and arms, nowhere near the origin where unplaced vertices start
            assertThat(p[3 * v + 1]).isBetween(0.7f, 1.6f);
        }
        assertThat(body.mesh().bounds(bounds)[4]).isGreaterThan(1.5f);
    }

    /**
     * The default T-shirt as the GUI wraps it (2 cm edges, 200 iterations): the knot at the armpits, where
     * the sleeve's underside, its cap and the side seam meet, is smoothed out (13 flipped triangles and 25 %
     * strain before the knots were smoothed).
     */
    @Test
    void theDefaultTshirtsArmpitsAreNotKnotted() {
        WrapRequest req = WrapRequest.of(body, BoneSet.fit(body), scene.pattern(), scene.bodyStrokes(), 0.02);
        WrapResult r = Wrapper.wrap(req, WrapListener.NONE);
        assertThat(r.quality().flippedTriangles()).as(r.quality().toString()).isZero();
        assertThat(r.quality().crossingEdges()).as(r.quality().toString()).isZero();
        assertThat(r.quality().edgeStrainMax()).as(r.quality().toString()).isLessThan(0.16);
        assertThat(r.quality().edgeStrainMean()).as(r.quality().toString()).isLessThanOrEqualTo(0.02);
    }

    /**
     * The sleeveless top at 1 cm: settling its armhole knots folds one triangle in and out from round to
     * round; the best round is kept (before, the last round was compared, lost to the unsettled garment, and
     * 23 % strain stayed at the armholes).
     */
    @Test
    void theSleevelessTopsArmholesAreSettled() {
        DefaultScene top = DefaultScene.sleevelessTop();
        WrapRequest req = WrapRequest.of(body, BoneSet.fit(body), top.pattern(), top.bodyStrokes(), 0.01);
        WrapResult r = Wrapper.wrap(req, WrapListener.NONE);
        assertThat(r.quality().edgeStrainMax()).as(r.quality().toString()).isLessThanOrEqualTo(0.10);
        assertThat(r.quality().flippedTriangles()).as(r.quality().toString()).isLessThanOrEqualTo(1);
        assertThat(r.quality().crossingEdges()).as(r.quality().toString()).isZero();
    }

    @Test
    void aFlippedPieceWrapsToo() {
        Pattern p = scene.pattern().withPiece(1, scene.pattern().pieces().get(1).withFlipped(true));
        WrapResult r = Wrapper.wrap(request(p, scene.bodyStrokes()), WrapListener.NONE);
        assertThat(r.quality().nanVertices()).isZero();
        assertThat(r.quality().penetratingVertices()).isZero();
        // the flipped piece keeps its own (clockwise) rest frame in the mesh, mirrored only for the cloth
        int f = r.mesh().pieceTriangleStart(1);
        assertThat(r.mesh().restSignedArea(f)).isNegative();
        assertThat(r.model().restArea[f]).isPositive();
    }

    @Test
    void aRefinedWrapKeepsEachTrianglesPieceAndPatternCoordinates() {
        WrapResult r = Wrapper.wrap(request(scene.pattern(), scene.bodyStrokes()).withRefine(true), WrapListener.NONE);
        PatternMesh mesh = r.mesh();
        int nf = r.model().triangleCount();
        assertThat(nf).isGreaterThan(mesh.triangleCount());
        assertThat(r.triPiece()).hasSize(nf);
        assertThat(r.cornerUv()).hasSize(6 * nf);
        assertThat(r.quality().nanVertices()).isZero();
        assertThat(r.quality().penetratingVertices()).isZero();
        // per piece, the refined triangles cover the piece's area, wound as the pattern's triangles are
        double[] area = new double[mesh.pieceCount()];
        float[] uv = r.cornerUv();
        for (int f = 0; f < nf; f++) {
            double a = 0.5 * ((uv[6 * f + 2] - uv[6 * f]) * (uv[6 * f + 5] - uv[6 * f + 1]) - (uv[6 * f + 4] - uv[6 * f]) * (uv[6 * f + 3] - uv[6 * f + 1]));
            int piece = r.triPiece()[f];
            assertThat(Math.signum(a)).as("triangle %d", f).isEqualTo(Math.signum(mesh.restSignedArea(mesh.pieceTriangleStart(piece))));
            area[piece] += Math.abs(a);
        }
        for (int i = 0; i < area.length; i++) assertThat(area[i]).as("piece %d", i).isCloseTo(mesh.restArea(i), within(1e-6));
    }

    @Test
    void wrappingTwiceGivesBitIdenticalPositions() {
        WrapRequest req = request(scene.pattern(), scene.bodyStrokes()).withRelaxIterations(5);
        float[] a = Wrapper.wrap(req, WrapListener.NONE).state().pos;
        float[] b = Wrapper.wrap(req, WrapListener.NONE).state().pos;
        assertThat(b).containsExactly(a);
    }

    /**
     * While the pieces grow apart (their seams cut open), the positions shown are still the garment's own,
     * one per welded vertex: the placed triangles the listener is shown keep their shape, but for those along
     * a seam not yet closed (a welded vertex is shown at one side's copy).
     */
    @Test
    void theGrowthShownHasThePlacedTrianglesInShape() {
        int[][] tri = new int[1][];
        float[][] rest = new float[1][];
        int[] shown = {0, 0};
        Wrapper.wrap(request(scene.pattern(), scene.bodyStrokes()), new WrapListener() {
            @Override
            public void meshed(PatternMesh mesh) {
                tri[0] = mesh.tri();
                rest[0] = mesh.cornerUv();
            }

            @Override
            public boolean progress(String phase, double fraction, float[] pos, boolean[] placed) {
                if (!phase.equals("growing")) return true;
                for (int f = 0; f < placed.length; f++) {
                    if (!placed[f]) continue;
                    shown[0]++;
                    if (longestStretch(tri[0], rest[0], pos, f) > 2) shown[1]++;
                }
                return true;
            }
        });
        assertThat(shown[0]).isGreaterThan(1000);
        assertThat(shown[1]).isLessThan(shown[0] / 50);
    }

    /** The largest ratio of an edge's length to its rest length in triangle f. */
    private static double longestStretch(int[] tri, float[] rest, float[] pos, int f) {
        double worst = 0;
        for (int k = 0; k < 3; k++) {
            int a = tri[3 * f + k], b = tri[3 * f + (k + 1) % 3];
            double l = Math.sqrt(Math.pow(pos[3 * a] - pos[3 * b], 2) + Math.pow(pos[3 * a + 1] - pos[3 * b + 1], 2)
                    + Math.pow(pos[3 * a + 2] - pos[3 * b + 2], 2));
            double r = Math.hypot(rest[6 * f + 2 * k] - rest[6 * f + 2 * ((k + 1) % 3)], rest[6 * f + 2 * k + 1] - rest[6 * f + 2 * ((k + 1) % 3) + 1]);
            worst = Math.max(worst, l / r);
        }
        return worst;
    }

    @Test
    void cancellingStopsTheWrap() {
        assertThatThrownBy(() -> Wrapper.wrap(request(scene.pattern(), scene.bodyStrokes()), (phase, f, pos, placed) -> !phase.equals("growing")))
                .isInstanceOf(CancellationException.class);
    }

    @Test
    void aCancelWhileTheCreasesAreMendedStopsTheWrap() {
        assertThatThrownBy(() -> Wrapper.wrap(request(scene.pattern(), scene.bodyStrokes()), (phase, f, pos, placed) -> !phase.equals("mending creases")))
                .isInstanceOf(CancellationException.class);
    }

    @Test
    void differentStrokeCountsAreRefused() {
        assertThatThrownBy(() -> Wrapper.wrap(request(scene.pattern(), scene.bodyStrokes().subList(0, 3)), WrapListener.NONE))
                .isInstanceOf(BadInputException.class)
                .hasMessageContaining("4 on the pattern but 3 on the body");
    }

    @Test
    void aBodyStrokeOffTheBodyIsRefused() {
        List<float[]> strokes = new ArrayList<>(scene.bodyStrokes());
        strokes.set(1, new float[] {0, 1.2f, -0.6f, 0, 1.0f, -0.6f});
        assertThatThrownBy(() -> Wrapper.wrap(request(scene.pattern(), strokes), WrapListener.NONE))
                .isInstanceOf(BadInputException.class)
                .hasMessageStartingWith("stroke 2: body point 1 is")
                .hasMessageContaining("from the body surface");
    }

    @Test
    void aPatternStrokeOffItsPieceIsRefused() {
        List<Stroke2D> strokes = new ArrayList<>(scene.pattern().strokes());
        strokes.set(0, new Stroke2D(0, new float[] {0, 0.40f, 0.9f, 0.40f}, 1));
        assertThatThrownBy(() -> Wrapper.wrap(request(scene.pattern().withStrokes(strokes), scene.bodyStrokes()), WrapListener.NONE))
                .isInstanceOf(BadInputException.class)
                .hasMessageStartingWith("stroke 1: point 2 lies")
                .hasMessageContaining("outside piece 'front'");
    }

    @Test
    void strokePairsOfVeryDifferentLengthsAreRefused() {
        List<Stroke2D> strokes = new ArrayList<>(scene.pattern().strokes());
        strokes.set(2, new Stroke2D(2, new float[] {0, 0.20f, 0, 0.19f}, 3));
        assertThatThrownBy(() -> Wrapper.wrap(request(scene.pattern().withStrokes(strokes), scene.bodyStrokes()), WrapListener.NONE))
                .isInstanceOf(BadInputException.class)
                .hasMessageStartingWith("stroke 3: the body stroke")
                .hasMessageContaining("differ");
    }

    @Test
    void aPieceWithNoStrokeAndNoSeamToOneIsRefused() {
        Pattern p = scene.pattern().withSeams(scene.pattern().seams().subList(0, 4)).withStrokes(scene.pattern().strokes().subList(0, 2));
        assertThatThrownBy(() -> Wrapper.wrap(request(p, scene.bodyStrokes().subList(0, 2)), WrapListener.NONE))
                .isInstanceOf(BadInputException.class)
                .hasMessageStartingWith("piece 'left sleeve': has no stroke and no seam path");
    }

    @Test
    void aPairDrawnInOppositeDirectionsUpAndDownIsRefused() {
        List<float[]> strokes = new ArrayList<>(scene.bodyStrokes());
        float[] down = strokes.get(0), up = new float[down.length];
        for (int i = 0; i < down.length; i += 3) System.arraycopy(down, down.length - 3 - i, up, i, 3);
        strokes.set(0, up);
        assertThatThrownBy(() -> Wrapper.wrap(request(scene.pattern(), strokes), WrapListener.NONE))
                .isInstanceOf(BadInputException.class)
                .hasMessage("stroke 1: runs down on piece 'front' but up the body, which would put the piece on upside down: "
                        + "draw one of them the other way");
        // turned upside down in the editor's layout, the piece shows its stroke running up: the pair agrees
        List<Piece> turned = new ArrayList<>(scene.pattern().pieces());
        Piece front = turned.get(0);
        turned.set(0, front.withLayout(front.tx(), front.ty(), Math.PI));
        Pattern p = new Pattern(turned, scene.pattern().seams(), scene.pattern().strokes());
        WrapResult r = Wrapper.wrap(request(p, strokes), WrapListener.NONE);
        assertThat(r.quality().nanVertices()).isZero();
        // placed along the reversed body stroke, the front lies on the front of the body
        assertThat(meanZ(r, 0)).isGreaterThan(0.05);
        // a loop runs neither up nor down: it is not checked
        List<Stroke2D> loops = new ArrayList<>(scene.pattern().strokes());
        loops.set(0, new Stroke2D(0, new float[] {-0.05f, 0.30f, 0.05f, 0.30f, 0.05f, 0.22f, -0.05f, 0.22f, -0.05f, 0.30f}, 1));
        List<BodyStroke> onBody = new ArrayList<>();
        for (float[] b : strokes) onBody.add(BodyStroke.onSurface(body, b, 0.01, new float[b.length / 3]));
        assertThatCode(() -> StrokeCheck.check(scene.pattern().withStrokes(loops), onBody, null)).doesNotThrowAnyException();
    }

    /** The mean z of a piece's cloth vertices. */
    private static double meanZ(WrapResult r, int piece) {
        double z = 0;
        int n = 0;
        for (int f = 0; f < r.mesh().triangleCount(); f++) {
            if (r.mesh().triPiece()[f] != piece) continue;
            for (int k = 0; k < 3; k++) {
                z += r.state().pos[3 * r.mesh().tri()[3 * f + k] + 2];
                n++;
            }
        }
        return z / n;
    }
}
