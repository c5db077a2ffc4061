package dev.kitsuke.pattern;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.mesh.TriMesh;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;

class DefaultPatternsTest {
    @Test
    void bothTshirtsHaveFourSewnPiecesWithMatchingSeams() {
        for (Pattern p : new Pattern[] {DefaultPatterns.tshirt(), DefaultPatterns.fittedTshirt()}) fourSewnPieces(p);
    }

    @Test
    void theFittedTshirtEndsItsShouldersOnTheBodysShoulderTips() {
        // shoulder seam (edge 3) from the shoulder tip to the neck side point; the body's tips are at x = 0.17 m
        double dropped = DefaultPatterns.tshirt().pieces().get(0).outline().edge(3).x0();
        double fitted = DefaultPatterns.fittedTshirt().pieces().get(0).outline().edge(3).x0();
        assertThat(fitted).isBetween(0.17, 0.19);
        assertThat(dropped).isGreaterThan(fitted + 0.01);
    }

    private static void fourSewnPieces(Pattern p) {
        assertThat(p.pieces()).extracting(Piece::name).containsExactly("front", "back", "left sleeve", "right sleeve");
        assertThat(p.seams()).hasSize(10);
        for (Seam s : p.seams()) assertThat(s.lengthsDiffer(p)).as("%s", s).isFalse();
        for (Piece piece : p.pieces()) {
            assertThat(OutlineValidator.isValid(piece.outline())).isTrue();
            assertThat(piece.outline().isCounterClockwise()).isTrue();
        }
        assertThat(p.strokes()).extracting(Stroke2D::order).containsExactly(1, 2, 3, 4);
        // every stroke lies inside its piece
        for (Stroke2D s : p.strokes()) {
            var poly = p.pieces().get(s.piece()).outline().toPolygon(0.005, new org.locationtech.jts.geom.GeometryFactory());
            for (int i = 0; i < s.pointCount(); i++) {
                assertThat(poly.contains(poly.getFactory().createPoint(new org.locationtech.jts.geom.Coordinate(s.x(i), s.y(i))))).isTrue();
            }
        }
    }

    @Test
    void tshirtFitsTheDefaultBodyWithEase() {
        Pattern p = DefaultPatterns.tshirt();
        // chest round: front and back widths at the chest, the body measures 0.86 m
        double round = 4 * DefaultPatterns.HALF_WIDTH;
        assertThat(round).isBetween(0.86 * 1.05, 0.86 * 1.25);
        // the sleeve opening (two cap halves) is as long as the armhole of front plus back
        assertThat(p.pieces().get(2).outline().edge(2).length() + p.pieces().get(2).outline().edge(3).length())
                .isCloseTo(p.pieces().get(0).outline().edge(2).length() + p.pieces().get(1).outline().edge(6).length(), within(1e-6));
    }

    @Test
    void bodyStrokesLieOnTheDefaultBodyAndMatchThePatternStrokes() {
        DefaultScene scene = DefaultScene.create();
        TriMesh body = ObjReader.read(Path.of("models/makehuman-default-apose.obj")).mesh();
        assertThat(scene.bodyStrokes()).hasSameSizeAs(scene.pattern().strokes());
        for (int k = 0; k < scene.bodyStrokes().size(); k++) {
            float[] s = scene.bodyStrokes().get(k);
            double len = 0;
            for (int i = 0; i < s.length; i += 3) {
                if (i > 0) len += Math.sqrt(sq(s[i] - s[i - 3]) + sq(s[i + 1] - s[i - 2]) + sq(s[i + 2] - s[i - 1]));
                double best = Double.MAX_VALUE;
                for (int v = 0; v < body.pos.length; v += 3) {
                    best = Math.min(best, sq(body.pos[v] - s[i]) + sq(body.pos[v + 1] - s[i + 1]) + sq(body.pos[v + 2] - s[i + 2]));
                }
                assertThat(Math.sqrt(best)).as("stroke %d point %d off the body", k + 1, i / 3).isLessThan(0.025);
            }
            // the body stroke is about as long as its pattern stroke (within 25%)
            double patternLen = scene.pattern().strokes().get(k).length();
            assertThat(len / patternLen).as("stroke %d length ratio", k + 1).isBetween(0.8, 1.25);
        }
    }

    private static double sq(double x) {
        return x * x;
    }
}
