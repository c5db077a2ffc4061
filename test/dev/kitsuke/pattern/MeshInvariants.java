package dev.kitsuke.pattern;

import static org.assertj.core.api.Assertions.assertThat;

import dev.kitsuke.mesh.MeshTopology;
import dev.kitsuke.mesh.TriMesh;
import java.util.Arrays;

/** The quality bars every pattern mesh must meet, as assertions. */
public final class MeshInvariants {
    private MeshInvariants() {
    }

    /**
     * Asserts min angle >= 20 degrees, area within 0.1% of each outline's, no duplicate vertices, winding
     * counter-clockwise from each piece's front, seams welded with matching orientation (every interior
     * edge is run both ways), and a finite, consistent rest frame per corner.
     *
     * @param p the pattern
     * @param m its mesh
     */
    public static void check(Pattern p, PatternMesh m) {
        assertThat(m.pieceCount()).isEqualTo(p.pieces().size());
        for (int i = 0; i < p.pieces().size(); i++) {
            Piece piece = p.pieces().get(i);
            String name = piece.name();
            assertThat(m.pieceTriangleStart(i + 1) - m.pieceTriangleStart(i)).as("triangles of %s", name).isPositive();
            assertThat(m.minAngleDegrees(i)).as("min angle of %s", name).isGreaterThanOrEqualTo(20.0);
            double a = piece.outline().area();
            assertThat(Math.abs(m.restArea(i) - a) / a).as("area error of %s", name).isLessThanOrEqualTo(0.001);
            for (int f = m.pieceTriangleStart(i); f < m.pieceTriangleStart(i + 1); f++) {
                assertThat(m.triPiece()[f]).isEqualTo(i);
                double s = m.restSignedArea(f);
                if (piece.flipped()) assertThat(s).as("winding of %s", name).isNegative();
                else assertThat(s).as("winding of %s", name).isPositive();
            }
        }
        for (float v : m.cornerUv()) assertThat(Float.isFinite(v)).isTrue();
        // two vertices never share a rest point of a piece (a vertex may have two there: a seam within a piece)
        int nv = m.vertexCount();
        float[] uv = m.cornerUv();
        int corners = m.triangleCount() * 3;
        long[] cell = new long[corners];
        for (int c = 0; c < corners; c++) {
            // 1 micrometre cells, piece index on top
            long qx = Math.round(uv[2 * c] * 1e6) & 0xffffffL, qy = Math.round(uv[2 * c + 1] * 1e6) & 0xffffffL;
            cell[c] = (long) m.triPiece()[c / 3] << 48 | qx << 24 | qy;
        }
        Integer[] order = new Integer[corners];
        for (int c = 0; c < corners; c++) order[c] = c;
        Arrays.sort(order, (x, y) -> Long.compare(cell[x], cell[y]));
        for (int k = 1; k < corners; k++) {
            if (cell[order[k]] == cell[order[k - 1]]) {
                assertThat(m.tri()[order[k]]).as("two vertices at one rest point").isEqualTo(m.tri()[order[k - 1]]);
            }
        }
        // welded and consistently oriented: no edge run twice the same way, none on more than two triangles
        TriMesh tm = m.toLayoutMesh();
        MeshTopology topo = new MeshTopology(tm);
        assertThat(topo.nonManifoldEdges).isZero();
        long[] half = new long[m.triangleCount() * 3];
        int[] t = m.tri();
        for (int f = 0; f < m.triangleCount(); f++) {
            for (int k = 0; k < 3; k++) half[3 * f + k] = (long) t[3 * f + k] * nv + t[3 * f + (k + 1) % 3];
        }
        Arrays.sort(half);
        for (int k = 1; k < half.length; k++) assertThat(half[k]).as("edge run twice the same way").isNotEqualTo(half[k - 1]);
        // seams are welded: the open boundary is what the seams leave
        double seamLength = 0;
        for (Seam s : p.seams()) seamLength += s.lengthA(p) + s.lengthB(p);
        double boundaryLength = 0;
        float[] lp = m.layoutPos();
        for (int e = 0; e < topo.edgeCount(); e++) {
            if (!topo.isBoundaryEdge(e)) continue;
            int f = topo.edgeTris[2 * e];
            for (int k = 0; k < 3; k++) {
                if (topo.triEdges[3 * f + k] != e) continue;
                int c0 = 3 * f + (k + 1) % 3, c1 = 3 * f + (k + 2) % 3;
                boundaryLength += Math.hypot(uv[2 * c0] - uv[2 * c1], uv[2 * c0 + 1] - uv[2 * c1 + 1]);
            }
        }
        assertThat(lp.length).isEqualTo(3 * nv);
        double perimeter = 0;
        for (Piece piece : p.pieces()) perimeter += piece.outline().perimeter();
        // the open boundary is the perimeter less both sides of every seam (chords are a little shorter)
        assertThat(boundaryLength).isCloseTo(perimeter - seamLength, org.assertj.core.api.Assertions.within(0.002 * perimeter + 1e-9));
    }
}
