package dev.kitsuke.scenario;

import dev.kitsuke.io.AtomicFiles;
import dev.kitsuke.mesh.ObjWriter;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.wrap.WrapResult;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Writes a scenario's results into a folder: {@code garment.obj} (in the body file's coordinates and
 * units; {@code vt} = the pattern's rest coordinates in metres, per triangle corner; one group per
 * piece) and {@code metrics.json} ({@link ScenarioMetrics}). Each file is written atomically; to make
 * the whole folder appear at once, write into an {@link dev.kitsuke.io.OutputFolder}.
 */
public final class ScenarioOutputs {
    /** Name of the garment file. */
    public static final String GARMENT = "garment.obj";
    /** Name of the metrics file. */
    public static final String METRICS = "metrics.json";

    private ScenarioOutputs() {
    }

    /**
     * @param pos #V*3 positions
     * @return how many vertices have a coordinate that is not finite
     */
    public static int nonFinite(float[] pos) {
        int n = 0;
        for (int v = 0; v < pos.length; v += 3) {
            if (!(Float.isFinite(pos[v]) && Float.isFinite(pos[v + 1]) && Float.isFinite(pos[v + 2]))) n++;
        }
        return n;
    }

    /**
     * @param inputs  the scenario's inputs
     * @param dressed its garment after its wrap and steps
     * @param folder  where to write
     * @return the metrics written
     * @throws IOException when a file cannot be written
     * @throws IllegalStateException when the garment has vertices that are not finite (a solver fault;
     *                               nothing is written then)
     */
    public static ScenarioMetrics write(ScenarioInputs inputs, Dressed dressed, Path folder) throws IOException {
        ScenarioMetrics m = ScenarioMetrics.of(inputs, dressed);
        WrapResult result = dressed.garment();
        int nan = nonFinite(result.state().pos);
        if (nan > 0) throw new IllegalStateException("the garment has " + nan + " vertices that are not finite");
        float[] pos = result.state().pos.clone();
        float scale = (float) (1 / inputs.bodyUnit().metres());
        if (scale != 1) for (int i = 0; i < pos.length; i++) pos[i] *= scale;
        List<String> groups = new ArrayList<>();
        for (Piece p : dressed.pattern().pieces()) groups.add(p.name());
        String[] header = {
            "Kitsuke wrap of " + inputs.scenario().file().getFileName(),
            "v: body file coordinates in " + inputs.bodyUnit().symbol() + "; vt: pattern rest coordinates in metres (piece frames)",
            "groups: pattern pieces"};
        // the pattern's own rest coordinates (the cloth's are mirrored for flipped pieces)
        ObjWriter.writeCornerUv(pos, result.model().tri, result.cornerUv(), result.triPiece(), groups,
                folder.resolve(GARMENT), header);
        AtomicFiles.write(folder.resolve(METRICS), m.toJson().getBytes(StandardCharsets.UTF_8));
        return m;
    }
}
