package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Seam;
import org.junit.jupiter.api.Test;

class SewToolTest {
    @Test
    void theEndsNearestTheTwoClicksMeet() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        SewTool t = new SewTool(ed);
        // front's right edge (edge 2, running up) near its bottom; back's left edge (edge 4, running down) near its bottom
        ed.click(t, 0.2, 0.05);
        assertThat(t.first()).isNotNull();
        assertThat(t.first().edge()).isEqualTo(1);
        ed.click(t, 0.3, 0.05);
        Pattern p = ed.current();
        assertThat(p.seams()).containsExactly(Seam.of(0, 1, 1, 3, true));
        assertThat(ed.selection()).isEqualTo(Selection.ofSeam(0));
        assertThat(ed.messages.get(ed.messages.size() - 1)).isEqualTo("Sewn: 'front' edge 2 (30.0 cm) to 'back' edge 4 (30.0 cm), bottom end to bottom end");
        assertThat(t.first()).isNull();
        // clicking near the top of the one and the bottom of the other sews them twisted: not reversed
        FakeEditor ed2 = new FakeEditor(Fixtures.twoRects());
        SewTool t2 = new SewTool(ed2);
        ed2.click(t2, 0.2, 0.25);
        ed2.click(t2, 0.3, 0.05);
        assertThat(ed2.current().seams()).containsExactly(Seam.of(0, 1, 1, 3, false));
        assertThat(ed2.messages.get(ed2.messages.size() - 1)).endsWith("'back' edge 4 (30.0 cm), bottom end to top end");
    }

    @Test
    void sewnEdgesAndTheSameEdgeAreRefusedAndEscapeForgetsTheFirstEdge() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        SewTool t = new SewTool(ed);
        ed.click(t, 0.2, 0.05);
        ed.click(t, 0.2, 0.2);
        assertThat(ed.lastRefusal()).isEqualTo("An edge cannot be sewn to itself; pick another edge");
        assertThat(ed.current().seams()).isEmpty();
        ed.click(t, 0.2, 0.05);
        ed.click(t, 0.3, 0.05);
        ed.click(t, 0.2, 0.1);
        assertThat(ed.lastRefusal()).isEqualTo("Edge 2 of 'front' is already sewn (seam 1); delete that seam first");
        assertThat(t.first()).isNull();
        // an edge of the same piece is fine: front's bottom to front's top
        ed.click(t, 0.05, 0.0);
        assertThat(t.cancel()).isTrue();
        assertThat(t.first()).isNull();
        ed.click(t, 0.05, 0.0);
        ed.click(t, 0.05, 0.3);
        assertThat(ed.current().seams()).hasSize(2);
        assertThat(ed.current().seams().get(1).pieceB()).isZero();
        // clicks away from any edge do nothing
        ed.click(t, 0.25, 0.5);
        assertThat(t.first()).isNull();
        assertThat(ed.current().seams()).hasSize(2);
    }

    @Test
    void differentLengthsAreFlagged() {
        Pattern p = Fixtures.twoRects();
        // make the back 31 cm tall on its left side: 3.2% longer
        p = p.withPiece(1, p.pieces().get(1).withOutline(Outline.polygon(-0.1, -0.15, 0.1, -0.15, 0.1, 0.15, -0.1, 0.16)));
        FakeEditor ed = new FakeEditor(p);
        SewTool t = new SewTool(ed);
        ed.click(t, 0.2, 0.05);
        ed.click(t, 0.3, 0.05);
        Seam s = ed.current().seams().get(0);
        assertThat(s.lengthsDiffer(ed.current())).isTrue();
        assertThat(ed.messages.get(ed.messages.size() - 1)).endsWith("lengths differ by more than 1%");
    }
}
