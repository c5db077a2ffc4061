package dev.kitsuke.project;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.body.Bone;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class ProjectRoundTripTest {
    @TempDir
    Path dir;

    @Test
    void everyFieldReadsBackAsWritten() {
        Project p = Projects.full(1);
        Project q = ProjectReader.read(ProjectWriter.toBytes(p), "p.kitsuke");
        assertThat(q).isEqualTo(p);
        // the parts compared one by one, so a weak equals cannot hide a loss
        assertThat(q.body()).isEqualTo(p.body());
        assertThat(q.pattern()).isEqualTo(p.pattern());
        assertThat(q.pattern().pieces().get(0).placement3d()).isEqualTo(p.pattern().pieces().get(0).placement3d());
        assertThat(q.pattern().pieces().get(3).flipped()).isTrue();
        assertThat(q.strokes()).isEqualTo(p.strokes());
        assertThat(q.strokes().strokes()).extracting(s -> s.surface() + " " + s.order()).containsExactly("BODY 2", "CLOTH 1");
        assertThat(q.strokes().strokes().get(1).clothBary()).containsExactly(p.strokes().strokes().get(1).clothBary());
        List<Bone> a = p.bones().bones(), b = q.bones().bones();
        assertThat(b).extracting(Bone::toString).containsExactlyElementsOf(a.stream().map(Bone::toString).toList());
        GarmentState g = p.garment(), h = q.garment();
        assertThat(h.pattern()).isEqualTo(g.pattern()).isNotEqualTo(q.pattern());
        assertThat(h.positions()).containsExactly(g.positions());
        assertThat(Float.floatToRawIntBits(h.positions()[1])).isEqualTo(Float.floatToRawIntBits(-0.0f));
        assertThat(h.pinned()).containsExactly(0, 5, 17);
        assertThat(h.model().tri).containsExactly(g.model().tri);
        assertThat(h.model().restUv).containsExactly(g.model().restUv);
        assertThat(h.model().level).containsExactly(g.model().level);
        assertThat(h.model().pendingCorner).containsExactly(g.model().pendingCorner);
        assertThat(h.mesh().triPiece()).containsExactly(g.mesh().triPiece());
        assertThat(h.mesh().cornerUv()).containsExactly(g.mesh().cornerUv());
        assertThat(h.mesh().layoutPos()).containsExactly(g.mesh().layoutPos());
        assertThat(h.mesh().vertexUv()).containsExactly(g.mesh().vertexUv());
        assertThat(h.mesh().vertexPiece()).containsExactly(g.mesh().vertexPiece());
        assertThat(h.mesh().edgeLength()).isEqualTo(0.04);
        assertThat(h.wrapMillis()).isEqualTo(712);
        assertThat(h.state().pinned[5]).isTrue();
        assertThat(q.camera()).isEqualTo(p.camera());
        assertThat(q.settings()).isEqualTo(p.settings());
        assertThat(q.settings().toggle("wireframe", false)).isTrue();
    }

    @Test
    void saveOpenSaveGivesIdenticalBytes() throws Exception {
        for (Project p : List.of(Projects.full(2), Projects.minimal())) {
            Path f = dir.resolve("a.kitsuke"), g = dir.resolve("b.kitsuke");
            ProjectWriter.write(p, f);
            ProjectWriter.write(ProjectReader.read(f), g);
            assertThat(Files.readAllBytes(g)).isEqualTo(Files.readAllBytes(f));
        }
    }

    @Test
    void aMinimalProjectLeavesOutTheOptionalParts() {
        Project p = Projects.minimal();
        String text = new String(ProjectWriter.toBytes(p), StandardCharsets.UTF_8);
        assertThat(text).startsWith("{\n  \"format\": \"kitsuke-project\",\n  \"version\": 1,")
                .doesNotContain("\"garment\"", "\"bones\"", "\"camera\"", "\r").endsWith("}\n");
        Project q = ProjectReader.read(text.getBytes(StandardCharsets.UTF_8), "m.kitsuke");
        assertThat(q).isEqualTo(p);
        assertThat(q.garment()).isNull();
        assertThat(q.bones()).isNull();
        assertThat(q.strokes().size()).isZero();
    }

    @Test
    void aGarmentOfTheEditorsPatternIsNotWrittenTwice() {
        Project p = Projects.full(3);
        Project same = new Project(p.body(), p.garment().pattern(), p.strokes(), p.bones(), p.garment(), p.camera(), p.settings());
        String text = new String(ProjectWriter.toBytes(same), StandardCharsets.UTF_8);
        assertThat(text.split("\"pieces\"", -1)).hasSize(2);
        Project q = ProjectReader.read(text.getBytes(StandardCharsets.UTF_8), "s.kitsuke");
        assertThat(q.garment().pattern()).isEqualTo(p.garment().pattern());
        assertThat(q.strokes().count(Surface.CLOTH)).isEqualTo(1);
    }

    @Test
    void anUnrefinedClothOmitsItsRefinementArrays() {
        Project p = Projects.full(4);
        GarmentState g = p.garment();
        var model = dev.kitsuke.cloth.ClothModel.builder().triangles(g.model().tri).restCorners(g.model().restUv).vertexCount(g.model().vertexCount).build();
        Project plain = p.withGarment(new GarmentState(g.pattern(), g.mesh(), model, g.positions(), g.pinned(), g.wrapMillis()));
        String text = new String(ProjectWriter.toBytes(plain), StandardCharsets.UTF_8);
        assertThat(text).doesNotContain("\"level\"", "\"pendingCorner\"");
        assertThat(ProjectReader.read(text.getBytes(StandardCharsets.UTF_8), "u.kitsuke")).isEqualTo(plain);
        // pieces of its own on a cloth with the mesh's triangles could only disagree with the mesh's
        String own = text.replaceFirst("\"restUv\"", "\"triPiece\": [0], \"cornerUv\": [0, 0, 0, 0, 0, 0], \"restUv\"");
        assertThatThrownBy(() -> ProjectReader.read(own.getBytes(StandardCharsets.UTF_8), "u.kitsuke")).isInstanceOf(dev.kitsuke.io.BadInputException.class)
                .hasMessageContaining("garment.cloth.triPiece: only for a cloth whose triangles are not the mesh's");
    }

    @Test
    void aClothWithOtherTrianglesThanTheMeshsKeepsTheirPiecesAndRestCorners() {
        Project p = Projects.full(5);
        GarmentState g = p.garment();
        int nf = g.mesh().triangleCount();
        // the mesh's triangles in reverse order stand for a refined cloth's: other triangles, pieces of their own
        int[] tri = new int[3 * nf], piece = new int[nf];
        float[] uv = new float[6 * nf], rest = new float[6 * nf];
        for (int f = 0; f < nf; f++) {
            System.arraycopy(g.mesh().tri(), 3 * (nf - 1 - f), tri, 3 * f, 3);
            System.arraycopy(g.mesh().cornerUv(), 6 * (nf - 1 - f), uv, 6 * f, 6);
            System.arraycopy(g.model().restUv, 6 * (nf - 1 - f), rest, 6 * f, 6);
            piece[f] = g.mesh().triPiece()[nf - 1 - f];
        }
        var model = dev.kitsuke.cloth.ClothModel.builder().triangles(tri).restCorners(rest).vertexCount(g.model().vertexCount).build();
        GarmentState other = new GarmentState(g.pattern(), g.mesh(), model, g.positions(), g.pinned(), g.wrapMillis(), piece, uv);
        assertThat(other.unrefined()).isFalse();
        Project q = p.withGarment(other);
        String text = new String(ProjectWriter.toBytes(q), StandardCharsets.UTF_8);
        assertThat(text.split("\"triPiece\"", -1)).as("the mesh's and the cloth's").hasSize(3);
        Project back = ProjectReader.read(text.getBytes(StandardCharsets.UTF_8), "r.kitsuke");
        assertThat(back).isEqualTo(q);
        assertThat(back.garment().triPiece()).containsExactly(piece);
        // without them (an older file) the pieces are not known
        GarmentState unknown = new GarmentState(g.pattern(), g.mesh(), model, g.positions(), g.pinned(), g.wrapMillis());
        assertThat(unknown.triPiece()).isNull();
        assertThat(ProjectReader.read(ProjectWriter.toBytes(p.withGarment(unknown)), "u.kitsuke").garment().triPiece()).isNull();
    }

    @Test
    void piecesThatDoNotCoverTheClothsTrianglesAreTakenAsNotKnown() {
        GarmentState g = Projects.full(6).garment();
        int nf = g.model().triangleCount();
        // a refined cloth loaded from an older project carries the mesh's pieces, one short here
        GarmentState s = GarmentState.of(g.pattern(), g.mesh(), g.model(), g.positions(), new boolean[g.model().vertexCount], g.wrapMillis(),
                java.util.Arrays.copyOf(g.mesh().triPiece(), nf - 1), java.util.Arrays.copyOf(g.mesh().cornerUv(), 6 * nf - 6));
        assertThat(s.triPiece()).isNull();
        assertThat(s.cornerUv()).isNull();
        GarmentState whole = GarmentState.of(g.pattern(), g.mesh(), g.model(), g.positions(), new boolean[g.model().vertexCount], g.wrapMillis(),
                g.mesh().triPiece(), g.mesh().cornerUv());
        assertThat(whole.triPiece()).isSameAs(g.mesh().triPiece());
    }
}
