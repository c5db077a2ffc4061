package dev.kitsuke.export;

import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.pattern.DefaultPatterns;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.PatternMesher;
import java.nio.file.Path;

/** The default T-shirt meshed coarsely and laid out flat, and the default body: quick export inputs. */
final class TestGarments {
    private TestGarments() {
    }

    /** @return the T-shirt at 5 cm edges, laid out flat at z = 0.2 m (its seams welded, so split for glTF) */
    static GarmentSurface tshirt() {
        Pattern p = DefaultPatterns.tshirt();
        PatternMesh m = PatternMesher.mesh(p, 0.05);
        float[] pos = m.layoutPos().clone();
        for (int i = 2; i < pos.length; i += 3) pos[i] = 0.2f;
        return GarmentSurface.of(m.tri(), pos, m.triPiece(), m.cornerUv(), p);
    }

    /** @return the default body's mesh, metres */
    static TriMesh body() {
        return ObjReader.read(Path.of(System.getProperty("user.dir")).resolve("models/makehuman-default-apose.obj")).mesh();
    }
}
