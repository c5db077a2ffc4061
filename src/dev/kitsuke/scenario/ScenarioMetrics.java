package dev.kitsuke.scenario;

import java.util.List;

import com.fasterxml.jackson.annotation.JsonPropertyOrder;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.json.JsonMapper;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.wrap.WrapResult;

/**
 * What {@code metrics.json} holds after a scenario's wrap and steps: the size and quality figures of
 * {@link ClothQuality} (measured by the exact checks, not by the solver's tracker) of the garment as
 * written, that is after the steps, the wrap's own figures before them ({@code wrapQuality}), and the
 * settings that made it. Strains are fractions (0.1 = 10 %). Fields are written in this order.
 *
 * @param wrapMillis          wall-clock time of the wrap (milliseconds)
 * @param clothVertices       #V
 * @param clothTriangles      #F
 * @param clothEdges          #E
 * @param penetratingVertices cloth vertices inside the body
 * @param crossingEdges       cloth edges crossing the body surface
 * @param flippedTriangles    triangles facing the body
 * @param nanCount            vertices with a coordinate that is not finite
 * @param maxStrain           largest edge strain |l / l0 - 1|
 * @param meanStrain          mean edge strain
 * @param maxAreaStrain       largest triangle area strain |A / A0 - 1|
 * @param meanAreaStrain      mean area strain
 * @param boneCrossingEdges   cloth edges through a bone capsule
 * @param meetsQualityBars    the garment as written meets all of: 0 NaN, 0 penetrating, 0 crossing, 0 flipped,
 *                            max strain ≤ 10 %, mean ≤ 2 %
 * @param bodyUnits           the unit the body file was read in
 * @param bones               where the bones came from
 * @param pieces              pattern pieces
 * @param strokes             stroke pairs
 * @param edgeLength          target cloth edge length (metres)
 * @param relaxIterations     relaxation iterations after growth
 * @param wrapQuality         the wrap's own figures, before the steps (the same as the top ones without steps)
 * @param steps               one entry per scenario step run after the wrap, with the figures after it
 */
@JsonPropertyOrder({"wrapMillis", "clothVertices", "clothTriangles", "clothEdges", "penetratingVertices", "crossingEdges",
    "flippedTriangles", "nanCount", "maxStrain", "meanStrain", "maxAreaStrain", "meanAreaStrain", "boneCrossingEdges",
    "meetsQualityBars", "bodyUnits", "bones", "pieces", "strokes", "edgeLength", "relaxIterations", "wrapQuality", "steps"})
public record ScenarioMetrics(long wrapMillis, int clothVertices, int clothTriangles, int clothEdges, int penetratingVertices,
                              int crossingEdges, int flippedTriangles, int nanCount, double maxStrain, double meanStrain,
                              double maxAreaStrain, double meanAreaStrain, int boneCrossingEdges, boolean meetsQualityBars,
                              String bodyUnits, String bones, int pieces, int strokes, double edgeLength, int relaxIterations,
                              ClothQuality wrapQuality, List<StepResult> steps) {
    private static final ObjectMapper JSON = JsonMapper.builder().enable(SerializationFeature.INDENT_OUTPUT).build();

    /**
     * @param inputs  the scenario's inputs
     * @param dressed its garment after its wrap and steps ({@link StepRunner#run(ScenarioInputs, WrapResult)})
     * @return the metrics, the top figures those of the garment after the last step
     */
    public static ScenarioMetrics of(ScenarioInputs inputs, Dressed dressed) {
        List<StepResult> steps = dressed.steps();
        ClothQuality q = steps.isEmpty() ? dressed.wrapQuality() : steps.get(steps.size() - 1).quality();
        Scenario s = inputs.scenario();
        return new ScenarioMetrics(dressed.wrapMillis(), q.vertices(), q.triangles(), q.edges(), q.penetratingVertices(), q.crossingEdges(),
                q.flippedTriangles(), q.nanVertices(), q.edgeStrainMax(), q.edgeStrainMean(), q.areaStrainMax(), q.areaStrainMean(),
                q.boneCrossingEdges(), q.meetsBars(), inputs.bodyUnit().symbol(), inputs.bonesSource(),
                inputs.request().pattern().pieces().size(), s.strokes().size(), s.edgeLength(), s.relaxIterations(),
                dressed.wrapQuality(), steps);
    }

    /** @return the metrics as indented JSON, fields in the documented order, ending with a newline */
    public String toJson() {
        try {
            return JSON.writeValueAsString(this) + "\n";
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("metrics cannot be written as JSON", e);
        }
    }
}
