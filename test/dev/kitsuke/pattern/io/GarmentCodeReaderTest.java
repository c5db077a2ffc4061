package dev.kitsuke.pattern.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.mesh.MeshTopology;
import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.MeshInvariants;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.PatternMesher;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Placement3D;
import dev.kitsuke.pattern.Seam;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;

class GarmentCodeReaderTest {
    static final Path SHIRT = Path.of(System.getProperty("user.dir")).resolve("../shared/patterns/garmentcode-shirt_specification.json");

    static Pattern gc(String json) {
        return GarmentCodeReader.read(json.replace('\'', '"').getBytes(StandardCharsets.UTF_8), "s.json");
    }

    /** A 40 x 30 cm panel whose top edge is given; loop counter-clockwise. */
    static String panel(String name, String top, double tz) {
        return "'" + name + "': {'translation': [0, 100, " + tz + "], 'rotation': [0, 0, 0], 'vertices': [[0,0],[40,0],[40,30],[0,30]],"
                + "'edges': [{'endpoints':[0,1]},{'endpoints':[1,2]},{'endpoints':[2,3]" + top + "},{'endpoints':[3,0]}]}";
    }

    @Test
    void shirtGivesEightPiecesAndEighteenSeamsOfMatchingLengths() {
        Assumptions.assumeTrue(Files.exists(SHIRT), "shared patterns absent");
        Pattern p = GarmentCodeReader.read(SHIRT);
        assertThat(p.pieces()).hasSize(8);
        assertThat(p.seams()).hasSize(18);
        assertThat(p.pieces()).extracting(Piece::name).contains("left_ftorso", "right_btorso", "left_sleeve_f", "right_sleeve_b");
        for (Seam s : p.seams()) {
            assertThat(s.lengthA(p)).isBetween(0.005, 0.6);
            assertThat(s.mismatch(p)).as("%s", s).isLessThan(0.005);
        }
        // back panels (placed behind, z < 0) run clockwise: their front is the far side
        for (Piece piece : p.pieces()) {
            Placement3D q = piece.placement3d().orElseThrow();
            if (piece.name().contains("torso")) assertThat(piece.flipped()).isEqualTo(q.tz() < 0);
        }
        // the torso panels' 3D vertices sit around the body in metres: front at +z, heights 0.5..1.5 m
        Piece front = p.pieces().get(p.indexOf("left_ftorso"));
        double[] d = front.placement3d().get().apply(front.outline().vertexX(2), front.outline().vertexY(2), new double[3]);
        assertThat(d[2]).isCloseTo(0.25, within(1e-9));
        assertThat(d[1]).isBetween(0.5, 1.5);
        // laid out flat without overlaps
        var gf = new org.locationtech.jts.geom.GeometryFactory();
        java.util.List<org.locationtech.jts.geom.Geometry> polys = new java.util.ArrayList<>();
        for (Piece piece : p.pieces()) {
            double[] xy = piece.outline().densify(0.01, 8), l = new double[2];
            org.locationtech.jts.geom.Coordinate[] c = new org.locationtech.jts.geom.Coordinate[xy.length / 2 + 1];
            for (int i = 0; i < xy.length / 2; i++) {
                piece.toLayout(xy[2 * i], xy[2 * i + 1], l);
                c[i] = new org.locationtech.jts.geom.Coordinate(l[0], l[1]);
            }
            c[c.length - 1] = c[0];
            polys.add(gf.createPolygon(c));
        }
        // apart, not edge to edge (outlines and name labels would run together), the back row below the front
        for (int i = 0; i < polys.size(); i++) {
            for (int j = i + 1; j < polys.size(); j++) {
                assertThat(polys.get(i).distance(polys.get(j))).as("%s to %s", p.pieces().get(i).name(), p.pieces().get(j).name())
                        .isGreaterThan(GarmentCodeReader.PIECE_GAP - 0.005);
            }
        }
        double frontBottom = Double.MAX_VALUE, backTop = -Double.MAX_VALUE;
        for (int i = 0; i < polys.size(); i++) {
            var env = polys.get(i).getEnvelopeInternal();
            if (p.pieces().get(i).placement3d().orElseThrow().tz() >= 0) frontBottom = Math.min(frontBottom, env.getMinY());
            else backTop = Math.max(backTop, env.getMaxY());
        }
        assertThat(backTop).isLessThan(frontBottom);
    }

    @Test
    void shirtSeamOrientationAgreesWithThe3dPlacement() {
        Assumptions.assumeTrue(Files.exists(SHIRT), "shared patterns absent");
        Pattern p = GarmentCodeReader.read(SHIRT);
        for (Seam s : p.seams()) {
            Piece a = p.pieces().get(s.pieceA()), b = p.pieces().get(s.pieceB());
            Edge ea = a.outline().edge(s.edgeA()), eb = b.outline().edge(s.edgeB());
            double[] a0 = a.placement3d().get().apply(ea.x0(), ea.y0(), new double[3]);
            double[] a1 = a.placement3d().get().apply(ea.x1(), ea.y1(), new double[3]);
            double[] b0 = b.placement3d().get().apply(eb.x0(), eb.y0(), new double[3]);
            double[] b1 = b.placement3d().get().apply(eb.x1(), eb.y1(), new double[3]);
            double same = dist(a0, b0) + dist(a1, b1), crossed = dist(a0, b1) + dist(a1, b0);
            // the pairing the seam makes is never the farther one in the panels' 3D placement
            if (s.reversed()) assertThat(crossed).as("%s", s).isLessThanOrEqualTo(same + 1e-3);
            else assertThat(same).as("%s", s).isLessThanOrEqualTo(crossed + 1e-3);
        }
    }

    @Test
    void shirtMeshesWithinTheQualityBarsAndWeldsIntoOneGarment() {
        Assumptions.assumeTrue(Files.exists(SHIRT), "shared patterns absent");
        Pattern p = GarmentCodeReader.read(SHIRT);
        PatternMesh m = PatternMesher.mesh(p, 0.01);
        MeshInvariants.check(p, m);
        int[] comp = new int[m.triangleCount()];
        assertThat(new MeshTopology(m.toLayoutMesh()).triangleComponents(comp)).isEqualTo(1);
        // openings: hem, neck, two sleeve ends
        assertThat(new MeshTopology(m.toLayoutMesh()).boundaryLoops(m.toLayoutMesh())).hasSize(4);
    }

    @Test
    void relativeCurvatureFollowsGarmentCodesEdgeFrame() {
        // top edge runs from (40,30) to (0,30): +y of its frame points down into the panel (-y)
        Pattern p = gc("{'pattern': {'panels': {" + panel("a", ", 'curvature': {'type': 'quadratic', 'params': [[0.5, 0.25]]}", 10)
                + "}, 'stitches': []}, 'properties': {'units_in_meter': 100}}");
        Edge top = p.pieces().get(0).outline().edge(2);
        double[] mid = top.point(0.5, new double[2]);
        // quadratic midpoint is halfway to the control point: (0.2, 0.30 - 0.05) m
        assertThat(mid[0]).isCloseTo(0.2, within(1e-12));
        assertThat(mid[1]).isCloseTo(0.25, within(1e-12));
        assertThat(p.pieces().get(0).flipped()).isFalse();
    }

    @Test
    void absoluteCurvatureAndOtherUnitsAreRead() {
        // millimetres, absolute control point at (200, 250) mm: the quadratic top's midpoint is (0.2, 0.275) m
        Pattern p = gc("{'pattern': {'panels': {'a': {'vertices': [[0,0],[400,0],[400,300],[0,300]], 'edges': [{'endpoints':[0,1]},"
                + "{'endpoints':[1,2]},{'endpoints':[2,3], 'curvature': {'type': 'quadratic', 'params': [[200, 250]]}},{'endpoints':[3,0]}]}}},"
                + "'properties': {'units_in_meter': 1000, 'curvature_coords': 'absolute'}}");
        double[] mid = p.pieces().get(0).outline().edge(2).point(0.5, new double[2]);
        assertThat(mid[0]).isCloseTo(0.2, within(1e-12));
        assertThat(mid[1]).isCloseTo(0.275, within(1e-12));
    }

    @Test
    void circleArcsBecomeCubicsAndSplitTheirSeams() {
        // a half-disc top (radius 20 cm, 180 degrees) sewn to a straight edge of another panel of the same length
        String arc = ", 'curvature': {'type': 'circle', 'params': [20, 0, 1]}";
        Pattern p = gc("{'pattern': {'panels': {" + panel("a", arc, 10) + ", 'b': {'translation': [0,0,0], 'rotation': [0,0,0],"
                + "'vertices': [[0,0],[62.83185307,0],[62.83185307,10],[0,10]], 'edges': [{'endpoints':[0,1]},{'endpoints':[1,2]},"
                + "{'endpoints':[2,3]},{'endpoints':[3,0]}]}}, 'stitches': [[{'panel':'a','edge':2},{'panel':'b','edge':0}]]}}");
        Piece a = p.pieces().get(0);
        // 4 GarmentCode edges, the arc in two cubics
        assertThat(a.outline().size()).isEqualTo(5);
        double arcLen = a.outline().edge(2).length() + a.outline().edge(3).length();
        assertThat(arcLen).isCloseTo(Math.PI * 0.2, within(1e-3 * Math.PI * 0.2));
        // sweep 1 from (40,30) to (0,30) bulges to the right of travel: up, out of the panel
        double[] mid = a.outline().edge(2).point(1, new double[2]);
        assertThat(mid[1]).isCloseTo(0.5, within(1e-9));
        assertThat(p.seams()).hasSize(2);
        double total = 0;
        for (Seam s : p.seams()) {
            total += s.lengthA(p);
            assertThat(s.lengthA(p)).isCloseTo(s.lengthB(p), within(2e-3));
        }
        assertThat(total).isCloseTo(arcLen, within(1e-9));
        MeshInvariants.check(p, PatternMesher.mesh(p, 0.02));
    }

    @Test
    void badSpecificationsNameTheElementAndTheReason() {
        assertThatThrownBy(() -> gc("{'pattern': ")).isInstanceOf(BadInputException.class).hasMessage("s.json: line 1, column 1: the JSON ends before the object that starts there is closed");
        assertThatThrownBy(() -> gc("{'pattern': {'panels': {'a': 1,, }}}")).isInstanceOf(BadInputException.class)
                .hasMessage("s.json: line 1, column 32: not valid JSON: unexpected character (','): was expecting double-quote to start field name");
        assertThatThrownBy(() -> gc("[1]")).hasMessage("s.json: top level is not a JSON object");
        assertThatThrownBy(() -> gc("{'pattern': {'panels': {}}}")).hasMessage("s.json: pattern.panels: missing or empty");
        assertThatThrownBy(() -> gc("{'pattern': {'panels': {" + panel("a", ", 'curvature': {'type': 'bspline', 'params': []}", 0) + "}}}"))
                .hasMessage("s.json: panel 'a' edge 2: unsupported curvature type 'bspline' (quadratic, cubic or circle)");
        assertThatThrownBy(() -> gc("{'pattern': {'panels': {" + panel("a", ", 'curvature': {'type': 'cubic', 'params': [[0.5, 0.1]]}", 0) + "}}}"))
                .hasMessage("s.json: panel 'a' edge 2: cubic curvature needs 2 control points, got 1");
        assertThatThrownBy(() -> gc("{'pattern': {'panels': {'a': {'vertices': [[0,0],[1,0],[1,1]], 'edges': [{'endpoints':[0,1]},{'endpoints':[2,0]}]}}}}"))
                .hasMessage("s.json: panel 'a' edge 1: starts at vertex 2, not where edge 0 ends (1)");
        assertThatThrownBy(() -> gc("{'pattern': {'panels': {'a': {'vertices': [[0,0],[1,0],[1,'x']], 'edges': [{'endpoints':[0,1]},{'endpoints':[1,2]},{'endpoints':[2,0]}]}}}}"))
                .hasMessage("s.json: panel 'a' vertex 2: must be a pair of numbers");
        assertThatThrownBy(() -> gc("{'pattern': {'panels': {" + panel("a", "", 0) + "}, 'stitches': [[{'panel':'a','edge':0},{'panel':'z','edge':1}]]}}"))
                .hasMessage("s.json: stitch 0: names unknown panel 'z'");
        assertThatThrownBy(() -> gc("{'pattern': {'panels': {" + panel("a", "", 0) + "}, 'stitches': [[{'panel':'a','edge':0},{'panel':'a','edge':9}]]}}"))
                .hasMessage("s.json: stitch 0: edge of panel 'a' must be an index in 0..3");
        // a bow-tie panel
        assertThatThrownBy(() -> gc("{'pattern': {'panels': {'bow': {'vertices': [[0,0],[10,10],[10,0],[0,10]], 'edges': "
                + "[{'endpoints':[0,1]},{'endpoints':[1,2]},{'endpoints':[2,3]},{'endpoints':[3,0]}]}}}}"))
                .hasMessageStartingWith("s.json: panel 'bow': outline crosses itself");
    }

    private static double dist(double[] a, double[] b) {
        return Math.sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
}
