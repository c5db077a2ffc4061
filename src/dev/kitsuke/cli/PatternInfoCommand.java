package dev.kitsuke.cli;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.PatternMesher;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import dev.kitsuke.pattern.Stroke2D;
import dev.kitsuke.pattern.io.PatternFiles;
import dev.kitsuke.project.Settings;
import java.io.IOException;
import java.math.BigDecimal;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code kitsuke pattern-info FILE}: reads a pattern (SVG, GarmentCode JSON or a project's), meshes it,
 * and prints JSON with each piece's area, perimeter and mesh statistics, each stroke's piece and order,
 * and each seam's two lengths.
 */
@Command(name = "pattern-info", mixinStandardHelpOptions = true,
        description = "Print a pattern's pieces (area, perimeter, mesh), strokes and seams (both lengths) as JSON.")
public final class PatternInfoCommand implements Callable<Integer> {
    @Parameters(paramLabel = "FILE", description = "an SVG pattern (FreeSewing included), a GarmentCode *_specification.json"
            + " or a project (.kitsuke: its pattern)")
    Path file;

    @Option(names = "--edge-length", defaultValue = "0.01", paramLabel = "M",
            description = "target mesh edge length in metres, 0.002..0.2 as for a wrap (default: ${DEFAULT-VALUE})")
    double edgeLength;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        // the range a scenario and a project take: the mesh figures are those a wrap would get
        if (!(edgeLength >= Settings.MIN_EDGE && edgeLength <= Settings.MAX_EDGE)) {
            throw new BadInputException("--edge-length", BigDecimal.valueOf(edgeLength).stripTrailingZeros().toPlainString() + " m is outside "
                    + Settings.MIN_EDGE + ".." + Settings.MAX_EDGE + " m");
        }
        Pattern p = PatternFiles.read(file);
        PatternMesh m = PatternMesher.mesh(p, edgeLength);
        ObjectMapper json = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);
        ObjectNode root = json.createObjectNode();
        root.put("file", file.toString());
        root.put("edgeLength", edgeLength);
        ArrayNode pieces = root.putArray("pieces");
        for (int i = 0; i < p.pieces().size(); i++) {
            Piece piece = p.pieces().get(i);
            ObjectNode n = pieces.addObject();
            n.put("name", piece.name());
            n.put("area", piece.outline().area());
            n.put("perimeter", piece.outline().perimeter());
            n.put("flipped", piece.flipped());
            ObjectNode ms = n.putObject("mesh");
            ms.put("vertices", m.pieceVertexCount(i));
            ms.put("triangles", m.pieceTriangleStart(i + 1) - m.pieceTriangleStart(i));
            ms.put("minAngleDegrees", m.minAngleDegrees(i));
            ms.put("area", m.restArea(i));
        }
        root.put("strokeCount", p.strokes().size());
        ArrayNode strokes = root.putArray("strokes");
        for (Stroke2D st : p.strokes()) {
            ObjectNode n = strokes.addObject();
            n.put("piece", p.pieces().get(st.piece()).name());
            n.put("order", st.order());
            n.put("points", st.pointCount());
            n.put("length", st.length());
            // where the editor shows them: the coordinates a scenario whose pattern is a project gives its strokes
            ArrayNode layout = n.putArray("layout");
            Piece on = p.pieces().get(st.piece());
            double[] q = new double[2];
            for (int i = 0; i < st.pointCount(); i++) {
                on.toLayout(st.x(i), st.y(i), q);
                layout.addArray().add(q[0]).add(q[1]);
            }
        }
        root.put("seamCount", p.seams().size());
        ArrayNode seams = root.putArray("seams");
        for (Seam s : p.seams()) {
            ObjectNode n = seams.addObject();
            n.put("pieceA", p.pieces().get(s.pieceA()).name());
            n.put("edgeA", s.edgeA());
            n.put("pieceB", p.pieces().get(s.pieceB()).name());
            n.put("edgeB", s.edgeB());
            n.put("reversed", s.reversed());
            n.put("lengthA", s.lengthA(p));
            n.put("lengthB", s.lengthB(p));
            n.put("lengthsDiffer", s.lengthsDiffer(p));
        }
        ObjectNode total = root.putObject("mesh");
        total.put("vertices", m.vertexCount());
        total.put("triangles", m.triangleCount());
        total.put("minAngleDegrees", m.minAngleDegrees(-1));
        total.put("area", m.restArea(-1));
        total.put("outlineArea", p.area());
        spec.commandLine().getOut().println(json.writeValueAsString(root));
        spec.commandLine().getOut().flush();
        return 0;
    }
}
