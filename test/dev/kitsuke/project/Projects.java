package dev.kitsuke.project;

import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.pattern.DefaultPatterns;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.PatternMesher;
import dev.kitsuke.pattern.Placement3D;
import dev.kitsuke.pattern.Segment2D;
import dev.kitsuke.wrap.GrowthMode;
import dev.kitsuke.wrap.StrokeSet;
import java.util.List;
import java.util.Map;
import java.util.Random;

/** Projects for the tests: one with every part filled in, awkward numbers included. */
final class Projects {
    private Projects() {
    }

    /** @return the default T-shirt, a piece flipped, with a fold and a 3D placement */
    static Pattern pattern() {
        Pattern p = DefaultPatterns.tshirt();
        p = p.withPiece(0, p.pieces().get(0).withFold(new Segment2D(0, 0, 0, 0.5)).withPlacement3d(new Placement3D(0.1, 1.2, 0.15, 90, -0.0, 1e-9)));
        return p.withPiece(3, p.pieces().get(3).withFlipped(true).withLayout(0.22, -0.3, Math.PI / 7));
    }

    /**
     * Every field set: a garment meshed from the pattern at 4 cm (positions perturbed by random bits,
     * -0.0 among them), refinement bookkeeping, pins, body and cloth strokes, bones, camera, toggles.
     *
     * @param seed for the random positions
     * @return the project
     */
    static Project full(long seed) {
        Pattern wrapped = pattern();
        // edits after the wrap: the garment keeps the pattern it was made from
        Pattern editor = wrapped.withPiece(1, wrapped.pieces().get(1).withLayout(0.3, 0.01, 0.1)).withStrokeRemoved(2);
        PatternMesh mesh = PatternMesher.mesh(wrapped, 0.04);
        float[] rest = mesh.cornerUv().clone();
        for (int f = 0; f < mesh.triangleCount(); f++) {
            if (mesh.restSignedArea(f) >= 0) continue;
            for (int k = 0; k < 3; k++) rest[6 * f + 2 * k] = -rest[6 * f + 2 * k];
        }
        int nf = mesh.triangleCount();
        int[] level = new int[nf], pending = new int[nf];
        Random r = new Random(seed);
        for (int f = 0; f < nf; f++) {
            level[f] = r.nextInt(3);
            pending[f] = r.nextInt(4) - 1;
        }
        ClothModel model = ClothModel.builder().triangles(mesh.tri()).restCorners(rest).vertexCount(mesh.vertexCount())
                .refinement(level, pending).build();
        float[] pos = new float[3 * model.vertexCount];
        for (int i = 0; i < pos.length; i++) {
            float f;
            do {
                f = Float.intBitsToFloat(r.nextInt());
            } while (!Float.isFinite(f));
            pos[i] = i % 7 == 0 ? f : (float) r.nextGaussian();
        }
        pos[1] = -0.0f;
        pos[2] = Float.MIN_VALUE;
        pos[3] = -Float.MAX_VALUE;
        GarmentState garment = new GarmentState(wrapped, mesh, model, pos, new int[] {0, 5, 17}, 712);
        StrokeSet strokes = StrokeSet.EMPTY.withBodyStroke(new float[] {0, 1.3f, 0.07f, -0.0f, 1.1f, 0.12f})
                .withBodyStroke(new float[] {0.1f, 1.2f, -0.05f, 0.1f, 1.0f, -0.05f, 0.1f, 0.9f, -0.06f})
                .withClothStroke(new float[] {0.01f, 1.25f, 0.09f, 0.02f, 1.2f, 0.1f}, new int[] {3, nf - 1}, new float[] {0.25f, 0.5f, 1f / 3, 1f / 3})
                .withRemoved(0);
        BoneSet bones = new BoneSet(List.of(new Bone("spine", 0, 0.95f, -0.02f, 0, 1.42f, -0.03f, 0.07f),
                new Bone("upperarm.L", 0.2f, 1.35f, 0, 0.45f, 1.1f, 0.01f, 0.04f)));
        CameraPose camera = new CameraPose(0.01f, 1.02f, -0.3f, 0.0f, (float) Math.sin(0.4), 0.0f, (float) Math.cos(0.4), 3.7f, false);
        Settings settings = Settings.of(0.015, GrowthMode.FROM_CLOTH, Map.of("wireframe", true, "bones", false, "strainMap", true));
        return new Project(BodyRef.embedded("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", LengthUnit.CM), editor, strokes, bones, garment, camera, settings);
    }

    /** @return the default body and pattern, nothing else */
    static Project minimal() {
        return new Project(BodyRef.defaultBody(), DefaultPatterns.tshirt(), StrokeSet.EMPTY, null, null, null, Settings.defaults());
    }
}
