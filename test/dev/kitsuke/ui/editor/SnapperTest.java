package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Set;
import org.junit.jupiter.api.Test;

class SnapperTest {
    @Test
    void pointsWinOverTheGridAndEachAxisSnapsOnItsOwn() {
        Snapper s = new Snapper();
        var p = Fixtures.twoRects();
        assertThat(s.snap(p, 0.203, 0.298, 0.005, Set.of(), -1, -1, new double[0])).isEqualTo(new Snapper.Result(0.2, 0.3, Snapper.Kind.POINT));
        // the front's corner does not attract when the front is being moved: the grid does
        assertThat(s.snap(p, 0.203, 0.298, 0.005, Set.of(0), -1, -1, new double[0])).isEqualTo(new Snapper.Result(0.2, 0.3, Snapper.Kind.GRID));
        // x is 2 mm off a grid line and snaps; y is 5 mm off and stays
        Snapper.Result r = s.snap(p, 0.652, 0.655, 0.003, Set.of(), -1, -1, new double[0]);
        assertThat(r.x()).isEqualTo(0.65);
        assertThat(r.y()).isEqualTo(0.655);
        // extra points (a piece being drawn) attract too
        assertThat(s.snap(p, 0.7031, 0.7, 0.005, Set.of(), -1, -1, new double[] {0.7033, 0.7012}).kind()).isEqualTo(Snapper.Kind.POINT);
        s.setEnabled(false);
        assertThat(s.snap(p, 0.203, 0.298, 0.005, Set.of(), -1, -1, new double[0])).isEqualTo(new Snapper.Result(0.203, 0.298, Snapper.Kind.NONE));
    }

    @Test
    void hitTestingFindsPiecesEdgesPointsAndStrokes() {
        var p = Fixtures.twoRects().withStrokeAdded(0, new float[] {-0.05f, 0, 0.05f, 0});
        assertThat(HitTester.pieceAt(p, 0.1, 0.1)).isZero();
        assertThat(HitTester.pieceAt(p, 0.25, 0.1)).isEqualTo(-1);
        assertThat(HitTester.vertexAt(p, 0.302, 0.299, 0.005, -1)).isEqualTo(new HitTester.VertexHit(1, 3));
        HitTester.EdgeHit e = HitTester.edgeAt(p, 0.498, 0.075, 0.005);
        assertThat(e.piece()).isEqualTo(1);
        assertThat(e.edge()).isEqualTo(1);
        assertThat(e.t()).isBetween(0.2499, 0.2501);
        assertThat(HitTester.edgeAt(p, 0.45, 0.075, 0.005)).isNull();
        assertThat(HitTester.strokeAt(p, 0.12, 0.152, 0.005)).isZero();
        assertThat(HitTester.strokeAt(p, 0.12, 0.16, 0.005)).isEqualTo(-1);
    }
}
