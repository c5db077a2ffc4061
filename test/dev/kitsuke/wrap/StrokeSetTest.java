package dev.kitsuke.wrap;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.util.List;
import org.junit.jupiter.api.Test;

class StrokeSetTest {
    private static float[] line(float x) {
        return new float[] {x, 1, 0, x, 1.1f, 0, x, 1.2f, 0};
    }

    private static List<Integer> numbers(StrokeSet s) {
        return s.strokes().stream().map(SurfaceStroke::order).toList();
    }

    @Test
    void strokesAreNumberedInDrawingOrderOnEachSurfaceApart() {
        StrokeSet s = StrokeSet.ofBody(List.of(line(0), line(1)))
                .withClothStroke(line(2), new int[] {4, 4, 5}, new float[] {0.2f, 0.2f, 0.3f, 0.3f, 0.1f, 0.1f})
                .withBodyStroke(line(3))
                .withClothStroke(line(4), new int[] {1, 2, 3}, new float[6]);
        assertThat(numbers(s)).containsExactly(1, 2, 1, 3, 2);
        assertThat(s.count(Surface.BODY)).isEqualTo(3);
        assertThat(s.count(Surface.CLOTH)).isEqualTo(2);
        assertThat(s.nextNumber(Surface.BODY)).isEqualTo(4);
        assertThat(s.strokes().get(2).clothTri()).containsExactly(4, 4, 5);
    }

    @Test
    void deletingLeavesAGapThatRenumberingCloses() {
        StrokeSet s = StrokeSet.ofBody(List.of(line(0), line(1), line(2), line(3))).withRemoved(1);
        assertThat(numbers(s)).containsExactly(1, 3, 4);
        // a new stroke takes the gap: a stroke deleted and drawn again gets its number back
        s = s.withBodyStroke(line(9));
        assertThat(numbers(s)).containsExactly(1, 3, 4, 2);
        s = s.withBodyStroke(line(8)).withRemoved(0);
        assertThat(numbers(s)).containsExactly(3, 4, 2, 5);
        StrokeSet r = s.withRenumbered();
        assertThat(numbers(r)).containsExactly(2, 3, 1, 4);
        // the strokes keep their relative order by number: the one numbered 3 is now 2
        assertThat(r.strokes().get(0).points()).containsExactly(line(2));
    }

    @Test
    void givingAStrokeANumberShiftsTheOnesBetween() {
        StrokeSet s = StrokeSet.ofBody(List.of(line(0), line(1), line(2), line(3)));
        StrokeSet moved = s.withNumber(3, 1);
        assertThat(numbers(moved)).containsExactly(2, 3, 4, 1);
        assertThat(moved.bodyPoints().get(0)).containsExactly(line(3));
        assertThat(moved.bodyPoints().get(1)).containsExactly(line(0));
        assertThat(numbers(moved.withNumber(3, 4))).containsExactly(1, 2, 3, 4);
        assertThatThrownBy(() -> s.withNumber(0, 5)).isInstanceOf(IllegalArgumentException.class).hasMessageContaining("1..4");
    }

    @Test
    void renumberingAndClearingLeaveTheOtherSurfaceAlone() {
        StrokeSet s = StrokeSet.ofBody(List.of(line(0), line(1), line(2)))
                .withClothStroke(line(5), new int[] {0, 0, 0}, new float[6])
                .withClothStroke(line(6), new int[] {0, 0, 0}, new float[6])
                .withRemoved(1).withRemoved(3);
        assertThat(numbers(s)).containsExactly(1, 3, 1);
        assertThat(numbers(s.withRenumbered())).containsExactly(1, 2, 1);
        assertThat(numbers(s.without(Surface.CLOTH))).containsExactly(1, 3);
        assertThat(s.without(Surface.BODY).count(Surface.BODY)).isZero();
    }

    @Test
    void aClothStrokeFollowsItsTriangles() {
        int[] tri = {0, 1, 2};
        SurfaceStroke s = SurfaceStroke.onCloth(new float[6], new int[] {0, 0}, new float[] {0, 0, 0.5f, 0.25f}, 1);
        float[] pos = {0, 0, 0, 2, 0, 0, 0, 4, 0};
        assertThat(s.positions(pos, tri, new float[6])).containsExactly(0, 0, 0, 1, 1, 0);
        pos[0] = 1;
        assertThat(s.positions(pos, tri, new float[6])[3]).isEqualTo(1.25f);
    }
}
