package dev.kitsuke.pattern;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import org.junit.jupiter.api.Test;

class FoldUnfolderTest {
    @Test
    void halfBecomesTheWholeMirroredPiece() {
        // right half of a bodice: fold on x = 0 from (0, 0.5) down to (0, 0), a curved neckline
        Outline half = new Outline(List.of(Edge.line(0, 0, 0.25, 0), Edge.line(0.25, 0, 0.25, 0.5),
                Edge.cubic(0.25, 0.5, 0.2, 0.4, 0.05, 0.4, 0, 0.42), Edge.line(0, 0.42, 0, 0)));
        Outline whole = FoldUnfolder.unfold(half, 1e-9);
        assertThat(whole.size()).isEqualTo(6);
        assertThat(whole.area()).isCloseTo(2 * half.area(), within(1e-12));
        assertThat(whole.isCounterClockwise()).isEqualTo(half.isCounterClockwise());
        assertThat(OutlineValidator.isValid(whole)).isTrue();
        // symmetric: every vertex has its mirror image
        for (int i = 0; i < whole.size(); i++) {
            double x = whole.vertexX(i), y = whole.vertexY(i);
            boolean found = false;
            for (int j = 0; j < whole.size(); j++) found |= Math.abs(whole.vertexX(j) + x) < 1e-12 && Math.abs(whole.vertexY(j) - y) < 1e-12;
            assertThat(found).isTrue();
        }
    }

    @Test
    void refusesOutlinesWithoutOneFoldRun() {
        assertThatThrownBy(() -> FoldUnfolder.unfold(Outline.polygon(0.1, 0, 1, 0, 1, 1, 0.1, 1), 1e-9))
                .hasMessageContaining("no straight edge lies on the fold");
        assertThatThrownBy(() -> FoldUnfolder.unfold(Outline.polygon(0, 0, 1, 0, 1, 1, 0, 1, 0, 0.7, 0.5, 0.5, 0, 0.3), 1e-9))
                .hasMessageContaining("separate runs");
        assertThatThrownBy(() -> FoldUnfolder.unfold(Outline.polygon(0, 0, 1, 0, -0.5, 1, 0, 1), 1e-9))
                .hasMessageContaining("both sides");
    }
}
