package dev.kitsuke.cloth;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import java.util.ArrayList;
import org.junit.jupiter.api.Test;

class CreaseMenderTest {
    @Test
    void aFoldFacingTheBodyIsTurnedBackAndNothingIsLeftInside() {
        Body body = BodyLoader.loadDefault(new ArrayList<>());
        // a 9 x 9 sheet 1 cm apart, 2-3 cm in front of the chest, facing out (+Z)
        GridCloth sheet = GridCloth.sheet(9, 9, 0.01f, -0.04f, 1.16f, 0.15f);
        ClothState state = ClothState.of(sheet.model(), sheet.pos());
        // fold it: the middle vertex pushed past its right neighbour, so the triangles between turn over
        int mid = 4 * 9 + 4;
        state.pos[3 * mid] += 0.016f;
        ClothQuality before = ClothQuality.measure(sheet.model(), state.pos, body, null);
        assertThat(before.flippedTriangles()).isPositive();

        RelaxParams params = RelaxParams.defaults().withGravityStep(0);
        Relaxer relaxer = new Relaxer(sheet.model(), body, null, params);
        int left = CreaseMender.mend(sheet.model(), state, body, relaxer, params.clothOffset(), 10, 3);

        ClothQuality after = ClothQuality.measure(sheet.model(), state.pos, body, null);
        assertThat(left).isZero();
        assertThat(after.flippedTriangles()).isZero();
        assertThat(after.crossingEdges()).isZero();
        assertThat(after.penetratingVertices()).isZero();
        assertThat(after.nanVertices()).isZero();
    }
}
