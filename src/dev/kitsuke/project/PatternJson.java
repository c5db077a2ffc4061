package dev.kitsuke.project;

import com.fasterxml.jackson.databind.JsonNode;
import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Placement3D;
import dev.kitsuke.pattern.Seam;
import dev.kitsuke.pattern.Segment2D;
import dev.kitsuke.pattern.Stroke2D;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/**
 * A pattern in a project file:
 * <pre>
 * {"pieces": [{"name": "front", "outline": [{"line": [x0, y0, x1, y1]}, {"cubic": [x0, y0, c1x, c1y, c2x, c2y, x1, y1]}, ...],
 *              "tx": 0.0, "ty": 0.0, "rotation": 0.0, "flipped": false, "fold": [x0, y0, x1, y1], "grain": [...],
 *              "placement3d": [tx, ty, tz, rx, ry, rz]}, ...],
 *  "seams": [{"pieceA": 0, "edgeA": 2, "spanA": [0.0, 1.0], "pieceB": 1, "edgeB": 4, "spanB": [0.0, 1.0], "reversed": true}, ...],
 *  "strokes": [{"piece": 0, "order": 1, "points": [x, y, ...]}, ...]}
 * </pre>
 * Metres, in each piece's frame; {@code fold}, {@code grain} and {@code placement3d} only when present.
 */
final class PatternJson {
    private static final Set<String> FIELDS = Set.of("pieces", "seams", "strokes");
    private static final Set<String> PIECE = Set.of("name", "outline", "tx", "ty", "rotation", "flipped", "fold", "grain", "placement3d");
    private static final Set<String> LINE = Set.of("line");
    private static final Set<String> CUBIC = Set.of("cubic");
    private static final Set<String> SEAM = Set.of("pieceA", "edgeA", "spanA", "pieceB", "edgeB", "spanB", "reversed");
    private static final Set<String> STROKE = Set.of("piece", "order", "points");

    private PatternJson() {
    }

    static void write(JsonOut out, String name, Pattern p) throws IOException {
        out.begin(name).beginArray("pieces");
        for (Piece pc : p.pieces()) {
            out.item().field("name", pc.name()).beginArray("outline");
            for (Edge e : pc.outline().edges()) {
                out.item();
                if (e.isCubic()) out.field("cubic", e.x0(), e.y0(), e.c1x(), e.c1y(), e.c2x(), e.c2y(), e.x1(), e.y1());
                else out.field("line", e.x0(), e.y0(), e.x1(), e.y1());
                out.end();
            }
            out.endArray().field("tx", pc.tx()).field("ty", pc.ty()).field("rotation", pc.rotation()).field("flipped", pc.flipped());
            if (pc.fold().isPresent()) out.field("fold", segment(pc.fold().get()));
            if (pc.grain().isPresent()) out.field("grain", segment(pc.grain().get()));
            if (pc.placement3d().isPresent()) {
                Placement3D q = pc.placement3d().get();
                out.field("placement3d", q.tx(), q.ty(), q.tz(), q.rx(), q.ry(), q.rz());
            }
            out.end();
        }
        out.endArray().beginArray("seams");
        for (Seam s : p.seams()) {
            out.item().field("pieceA", s.pieceA()).field("edgeA", s.edgeA()).field("spanA", s.a0(), s.a1())
                    .field("pieceB", s.pieceB()).field("edgeB", s.edgeB()).field("spanB", s.b0(), s.b1()).field("reversed", s.reversed()).end();
        }
        out.endArray().beginArray("strokes");
        for (Stroke2D s : p.strokes()) out.item().field("piece", s.piece()).field("order", s.order()).field("points", s.points()).end();
        out.endArray().end();
    }

    private static double[] segment(Segment2D s) {
        return new double[] {s.x0(), s.y0(), s.x1(), s.y1()};
    }

    static Pattern read(JsonIn in, JsonNode n, String path) {
        in.object(n, path, FIELDS);
        List<Piece> pieces = new ArrayList<>();
        JsonNode arr = in.array(n.get("pieces"), path + ".pieces");
        for (int i = 0; i < arr.size(); i++) pieces.add(piece(in, arr.get(i), path + ".pieces[" + i + "]"));
        List<Seam> seams = new ArrayList<>();
        arr = in.array(n.get("seams"), path + ".seams");
        for (int i = 0; i < arr.size(); i++) {
            String at = path + ".seams[" + i + "]";
            JsonNode s = in.object(arr.get(i), at, SEAM);
            double[] a = in.doubles(s.get("spanA"), at + ".spanA", 2), b = in.doubles(s.get("spanB"), at + ".spanB", 2);
            try {
                seams.add(new Seam(in.integer(s.get("pieceA"), at + ".pieceA"), in.integer(s.get("edgeA"), at + ".edgeA"), a[0], a[1],
                        in.integer(s.get("pieceB"), at + ".pieceB"), in.integer(s.get("edgeB"), at + ".edgeB"), b[0], b[1],
                        in.bool(s.get("reversed"), at + ".reversed")));
            } catch (IllegalArgumentException e) {
                throw in.bad(at, e.getMessage());
            }
        }
        List<Stroke2D> strokes = new ArrayList<>();
        arr = in.array(n.get("strokes"), path + ".strokes");
        for (int i = 0; i < arr.size(); i++) {
            String at = path + ".strokes[" + i + "]";
            JsonNode s = in.object(arr.get(i), at, STROKE);
            try {
                strokes.add(new Stroke2D(in.integer(s.get("piece"), at + ".piece"), in.floats(s.get("points"), at + ".points"),
                        in.integer(s.get("order"), at + ".order")));
            } catch (IllegalArgumentException e) {
                throw in.bad(at, e.getMessage());
            }
        }
        try {
            return new Pattern(pieces, seams, strokes);
        } catch (IllegalArgumentException e) {
            throw in.bad(path, e.getMessage());
        }
    }

    private static Piece piece(JsonIn in, JsonNode n, String at) {
        in.object(n, at, PIECE);
        JsonNode arr = in.array(n.get("outline"), at + ".outline");
        List<Edge> edges = new ArrayList<>();
        for (int i = 0; i < arr.size(); i++) {
            String e = at + ".outline[" + i + "]";
            JsonNode en = arr.get(i);
            if (en != null && en.has("cubic")) {
                in.object(en, e, CUBIC);
                double[] c = in.doubles(en.get("cubic"), e + ".cubic", 8);
                edges.add(Edge.cubic(c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7]));
            } else {
                in.object(en, e, LINE);
                double[] c = in.doubles(en.get("line"), e + ".line", 4);
                edges.add(Edge.line(c[0], c[1], c[2], c[3]));
            }
        }
        try {
            Outline outline = new Outline(edges);
            return new Piece(in.text(n.get("name"), at + ".name"), outline, in.dbl(n.get("tx"), at + ".tx"), in.dbl(n.get("ty"), at + ".ty"),
                    in.dbl(n.get("rotation"), at + ".rotation"), in.bool(n.get("flipped"), at + ".flipped"),
                    segment(in, n.get("fold"), at + ".fold"), segment(in, n.get("grain"), at + ".grain"), placement(in, n.get("placement3d"), at));
        } catch (IllegalArgumentException e) {
            throw in.bad(at, e.getMessage());
        }
    }

    private static Segment2D segment(JsonIn in, JsonNode n, String path) {
        if (n == null) return null;
        double[] s = in.doubles(n, path, 4);
        return new Segment2D(s[0], s[1], s[2], s[3]);
    }

    private static Placement3D placement(JsonIn in, JsonNode n, String at) {
        if (n == null) return null;
        double[] p = in.doubles(n, at + ".placement3d", 6);
        return new Placement3D(p[0], p[1], p[2], p[3], p[4], p[5]);
    }
}
