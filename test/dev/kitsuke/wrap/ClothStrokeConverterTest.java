package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Stroke2D;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class ClothStrokeConverterTest {
    /** Three triangles: 0 and 1 on piece 0 (rest corners in metres), 2 on piece 1. */
    private static final int[] TRI_PIECE = {0, 0, 1};
    private static final float[] CORNER_UV = {
        0, 0, 1, 0, 0, 1,
        1, 0, 1, 1, 0, 1,
        5, 5, 6, 5, 5, 6};

    @Test
    void barycentricsOverTheRestCornersGiveThePatternPoints() {
        Stroke2D s = ClothStrokeConverter.toPattern(TRI_PIECE, CORNER_UV, new int[] {0, 1}, new float[] {0.25f, 0.25f, 0.5f, 0.5f}, 3);
        assertThat(s.piece()).isZero();
        assertThat(s.order()).isEqualTo(3);
        // triangle 0 at (0.25, 0.25) is (0.25, 0.25); triangle 1 at b1 = b2 = 0.5 is the midpoint of (1, 1) and (0, 1)
        assertThat(s.points()).containsExactly(0.25f, 0.25f, 0.5f, 1f);
    }

    @Test
    void aStrokeOverASeamKeepsItsLongestStretchOnOnePiece() {
        int[] tri = {2, 2, 0, 0, 1, 2};
        float[] bary = {0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0.5f, 0.5f};
        Stroke2D s = ClothStrokeConverter.toPattern(TRI_PIECE, CORNER_UV, tri, bary, 1);
        assertThat(s.piece()).isZero();
        assertThat(s.points()).containsExactly(0, 0, 1, 0, 0, 1);
    }

    @Test
    void aStrokeWithOnePointOnEachPieceIsRefused() {
        assertThatThrownBy(() -> ClothStrokeConverter.toPattern(TRI_PIECE, CORNER_UV, new int[] {0, 2}, new float[4], 2))
                .isInstanceOf(BadInputException.class).hasMessageStartingWith("cloth stroke 2: ");
        assertThatThrownBy(() -> ClothStrokeConverter.toPattern(TRI_PIECE, CORNER_UV, new int[] {1, 1}, new float[4], 1))
                .isInstanceOf(BadInputException.class);
    }

    @Test
    void aStrokeDrawnOnTheDressedShirtWrapsItAgainOntoItsBodyStroke() {
        Body body = BodyLoader.loadDefault(new ArrayList<>());
        DefaultScene scene = DefaultScene.create();
        WrapResult dressed = Wrapper.wrap(WrapRequest.of(body, BoneSet.none(), scene.pattern(), scene.bodyStrokes(), 0.02)
                .withRelaxIterations(10), WrapListener.NONE);
        // a vertical drag down the front of the dressed shirt
        StrokeRays rays = new StrokeRays(body, 0.004f);
        float[] pos = dressed.state().pos;
        int[] tri = dressed.model().tri;
        for (float y = 1.25f; y >= 1.05f; y -= 0.01f) assertThat(rays.addClothRay(pos, tri, 0.02f, y, 3, 0, 0, -1)).isTrue();
        StrokeSet strokes = StrokeSet.EMPTY.withClothStroke(rays.front(), rays.clothTri(), rays.clothBary());
        Pattern again = ClothStrokeConverter.toPattern(scene.pattern(), dressed.mesh(), strokes);
        assertThat(again.strokes()).hasSize(1);
        Stroke2D s = again.strokes().get(0);
        // the stroke lies on a front piece and is about as long on the pattern as on the cloth (strain is small)
        assertThat(again.pieces().get(s.piece()).name().toLowerCase()).contains("front");
        assertThat(s.length()).isCloseTo(0.20, within(0.03));
        // wrap again: the drawn front line goes onto a line 10 cm lower on the body's front
        float[] onBody = rays.front();
        for (int i = 1; i < onBody.length; i += 3) onBody[i] -= 0.10f;
        WrapResult moved = Wrapper.wrap(WrapRequest.of(body, BoneSet.none(), again, List.of(onBody), 0.02).withRelaxIterations(10),
                WrapListener.NONE);
        assertThat(moved.quality().nanVertices()).isZero();
        assertThat(meanY(moved.state().pos)).isLessThan(meanY(pos) - 0.05);
    }

    private static double meanY(float[] pos) {
        double sum = 0;
        for (int i = 1; i < pos.length; i += 3) sum += pos[i];
        return sum / (pos.length / 3);
    }
}
