package dev.kitsuke.export;

import dev.kitsuke.io.AtomicFiles;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.ObjWriter;
import java.io.BufferedWriter;
import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;

/**
 * Writes a garment as Wavefront OBJ with a material library beside it ({@code NAME.obj} and
 * {@code NAME.mtl}). {@code vt} are the pattern's rest coordinates in metres in each piece's frame, so a
 * fabric texture whose image is 1 m of cloth maps onto the garment as it would onto the cut pieces; the
 * material names a placeholder texture ({@link #TEXTURE}) to swap for the fabric's. Welded seam vertices
 * stay one {@code v} with a {@code vt} per piece, so the garment stays closed at its seams; one group per
 * piece. Both files are written atomically, the material first.
 */
public final class ObjExporter {
    /** The material every face uses. */
    public static final String MATERIAL = "fabric";
    /** The texture the material names, to be replaced by the fabric's image. */
    public static final String TEXTURE = "fabric.png";

    private ObjExporter() {
    }

    /**
     * @param g    the garment, metres
     * @param obj  the OBJ file; the MTL goes beside it with the same name
     * @param unit the unit to write positions in (the body file's, so the garment lies on it); not AUTO
     * @return the MTL file written
     * @throws IOException when a file cannot be written (an older one is then left as it was)
     */
    public static Path write(GarmentSurface g, Path obj, LengthUnit unit) throws IOException {
        if (unit == LengthUnit.AUTO) throw new IllegalArgumentException("a definite unit is needed");
        Path mtl = mtlFor(obj);
        AtomicFiles.write(mtl, mtlText().getBytes(StandardCharsets.UTF_8));
        float scale = (float) (1 / unit.metres());
        float[] pos = g.pos().clone();
        if (scale != 1) for (int i = 0; i < pos.length; i++) pos[i] *= scale;
        String[] header = {
            "Kitsuke garment: " + g.vertexCount() + " vertices, " + g.triangleCount() + " triangles",
            "v: " + unit.symbol() + "; vt: pattern rest coordinates in metres (piece frames); groups: pattern pieces"};
        String[] lib = {mtl.getFileName().toString(), MATERIAL};
        AtomicFiles.write(obj, out -> {
            Writer w = new BufferedWriter(new OutputStreamWriter(out, StandardCharsets.UTF_8));
            ObjWriter.writeCornerUv(pos, g.tri(), g.cornerUv(), g.triPiece(), g.pieceNames(), w, header, lib);
            w.flush();
        });
        return mtl;
    }

    /**
     * @param obj an OBJ file
     * @return its material library: the same name with {@code .mtl}
     */
    public static Path mtlFor(Path obj) {
        String n = obj.getFileName().toString();
        int dot = n.lastIndexOf('.');
        return obj.resolveSibling((dot > 0 ? n.substring(0, dot) : n) + ".mtl");
    }

    /** @return the material library's text */
    static String mtlText() {
        return "# Kitsuke garment material. Texture coordinates are in metres of cloth: an image of 1 m x 1 m of\n"
                + "# fabric repeats once per metre; for an image of 0.5 m, write map_Kd -s 2 2 1 " + TEXTURE + "\n"
                + "newmtl " + MATERIAL + "\n"
                + "Ka 0 0 0\n"
                + "Kd 1 1 1\n"
                + "Ks 0 0 0\n"
                + "d 1\n"
                + "illum 1\n"
                + "map_Kd " + TEXTURE + "\n";
    }
}
