package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import java.util.List;
import org.junit.jupiter.api.Test;

class TransformToolsTest {
    @Test
    void rotateAboutTheBoxCentre() {
        FakeEditor ed = new FakeEditor(Fixtures.twoRects());
        RotateTool t = new RotateTool(ed);
        // from straight right of the front's centre (0.1, 0.15) to straight above it: +90 degrees
        ed.press(t, 0.18, 0.15);
        ed.drag(t, 0.15, 0.2);
        ed.drag(t, 0.1, 0.23);
        ed.release(t, 0.1, 0.23);
        Piece pc = ed.current().pieces().get(0);
        assertThat(pc.rotation()).isCloseTo(Math.PI / 2, within(1e-9));
        double[] c = pc.toLayout(0, 0, new double[2]);
        assertThat(c[0]).isCloseTo(0.1, within(1e-12));
        assertThat(c[1]).isCloseTo(0.15, within(1e-12));
        assertThat(ed.selection()).isEqualTo(Selection.ofPiece(0));
    }

    @Test
    void scaleFollowsTheDistanceFromTheCentreAndEscapeCancels() {
        Pattern start = Fixtures.twoRects();
        FakeEditor ed = new FakeEditor(start);
        ScaleTool t = new ScaleTool(ed);
        ed.press(t, 0.45, 0.15);
        ed.drag(t, 0.475, 0.15);
        assertThat(t.cancel()).isTrue();
        ed.release(t, 0.475, 0.15);
        assertThat(ed.current()).isEqualTo(start);
        ed.dragLine(t, 0.45, 0.15, 0.475, 0.15, 5);
        assertThat(ed.current().pieces().get(1).outline().area()).isCloseTo(0.06 * 1.5 * 1.5, within(1e-9));
    }

    @Test
    void selectionDropsWhatNoLongerExists() {
        Pattern one = new Pattern(List.of(Fixtures.rect("a", 0, 0)));
        assertThat(new Selection(List.of(0, 3), -1, 2, -1).validIn(one)).isEqualTo(Selection.ofPiece(0));
        assertThat(Selection.ofPoint(0, 7).validIn(one)).isEqualTo(Selection.ofPiece(0));
        assertThat(Selection.ofPiece(1).togglePiece(0).togglePiece(1)).isEqualTo(Selection.ofPiece(0));
    }

    @Test
    void wireframeMeshesTheLayoutAndReportsFailures() {
        List<String> lines = new java.util.ArrayList<>();
        MeshOverlay m = new MeshOverlay(lines::add, () -> { });
        Pattern p = Fixtures.twoRects();
        m.meshNow(p);
        assertThat(m.mesh().pieceCount()).isEqualTo(2);
        assertThat(m.mesh().restArea(1)).isCloseTo(0.06, within(1e-6));
        assertThat(m.showsPattern(p)).isTrue();
        assertThat(m.showsPattern(SelectTool.translated(p, List.of(0), 0.01, 0))).isFalse();
        assertThat(lines.get(0)).matches("Mesh at 1\\.0 cm: \\d+ vertices, \\d+ triangles");
        Pattern bad = p.withPiece(0, p.pieces().get(0).withOutline(dev.kitsuke.pattern.Outline.polygon(0, 0, 0.2, 0.3, 0.2, 0, 0, 0.3)));
        m.meshNow(bad);
        assertThat(m.mesh()).isNull();
        assertThat(lines.get(1)).startsWith("Cannot mesh: piece 'front'");
    }
}
