package dev.kitsuke.pattern.io;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.io.JsonFaults;
import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.OutlineValidator;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Placement3D;
import dev.kitsuke.pattern.Seam;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.Iterator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;

/**
 * Reads a GarmentCode pattern specification ({@code *_specification.json}): panels become pieces, stitches
 * seams.
 * <ul>
 * <li>Vertices are in {@code properties.units_in_meter} (100: cm); curvature control points are relative
 *     to their edge (x along start to end, y along the edge turned 90 degrees counter-clockwise, both as
 *     fractions of the edge's length) unless {@code curvature_coords} is {@code absolute}. Quadratic and
 *     cubic curves are kept exactly; a {@code circle} arc ({@code [radius, large_arc, sweep]}, as in SVG)
 *     becomes cubics of at most 90 degrees, so one GarmentCode edge may become several edges here.</li>
 * <li>A panel's outer side follows its edge loop: the loop's right-hand normal, after the panel's 3D
 *     rotation, points away from the body. So a loop running clockwise in the panel's frame makes a
 *     flipped piece. The 3D translation and rotation are kept as {@link Piece#placement3d()}.</li>
 * <li>Each stitch's orientation follows from the loop directions: two panels whose loops both run
 *     counter-clockwise seen from their outer sides meet end to start ({@code reversed}).</li>
 * </ul>
 * Pieces keep the file's panel order ({@code panel_order} when given) and are laid out as seen from the
 * front: panels at z >= 0 at their 3D x and y, moved sideways apart until each is at least
 * {@value #PIECE_GAP} m from the others (so that outlines and name labels stay apart), those behind them
 * likewise in a second row below.
 * {@link #readImported} also gives each piece's panel name and its map from panel coordinates (in the
 * file's units) to the piece frame: a scale by 1 / {@code units_in_meter}.
 */
public final class GarmentCodeReader {
    private static final ObjectMapper JSON = new ObjectMapper();
    /** Space between the row of front panels and the row of back panels, metres. */
    private static final double LAYOUT_GAP = 0.1;
    /** Least space between two panels of a row, metres. */
    static final double PIECE_GAP = 0.04;

    private final String file;

    private GarmentCodeReader(String file) {
        this.file = file;
    }

    /** One panel as read: its piece and, per GarmentCode edge, its edges here with their arc-length cuts. */
    private static final class Panel {
        Piece piece;
        int[] firstEdge;
        double[][] cuts;
    }

    /**
     * @param path a GarmentCode specification file
     * @return the pattern
     * @throws BadInputException when the file cannot be read or used
     */
    public static Pattern read(Path path) {
        return readImported(path).pattern();
    }

    /**
     * @param path a GarmentCode specification file
     * @return the pattern with each piece's panel name and its map from panel coordinates
     * @throws BadInputException when the file cannot be read or used
     */
    public static ImportedPattern readImported(Path path) {
        byte[] bytes = FileFaults.readAll(path);
        return readImported(bytes, path.getFileName().toString());
    }

    /**
     * @param bytes the JSON document
     * @param name  the file name, for messages
     * @return the pattern
     * @throws BadInputException when the document cannot be used
     */
    public static Pattern read(byte[] bytes, String name) {
        return readImported(bytes, name).pattern();
    }

    /**
     * @param bytes the JSON document
     * @param name  the file name, for messages
     * @return the pattern with each piece's panel name and its map from panel coordinates
     * @throws BadInputException when the document cannot be used
     */
    public static ImportedPattern readImported(byte[] bytes, String name) {
        JsonNode root;
        try {
            root = JSON.readTree(bytes);
        } catch (JsonProcessingException e) {
            throw JsonFaults.of(name, e);
        } catch (IOException e) {
            throw FileFaults.reading(name, e);
        }
        return new GarmentCodeReader(name).pattern(root);
    }

    private ImportedPattern pattern(JsonNode root) {
        if (root == null || !root.isObject()) throw new BadInputException(file, "top level is not a JSON object");
        JsonNode pat = root.path("pattern");
        JsonNode panels = pat.path("panels");
        if (!panels.isObject() || panels.isEmpty()) throw new BadInputException(file + ": pattern.panels", "missing or empty");
        JsonNode props = root.path("properties");
        double unitsInMetre = props.path("units_in_meter").asDouble(100);
        if (!(unitsInMetre > 0)) throw new BadInputException(file + ": properties.units_in_meter", "must be positive");
        boolean absolute = "absolute".equals(props.path("curvature_coords").asText("relative"));
        // panel order: panel_order when it names every panel, else the file's order
        List<String> names = new ArrayList<>();
        for (Iterator<String> it = panels.fieldNames(); it.hasNext(); ) names.add(it.next());
        JsonNode order = pat.path("panel_order");
        if (order.isArray() && order.size() == names.size()) {
            List<String> o = new ArrayList<>();
            for (JsonNode n : order) o.add(n.asText());
            if (o.containsAll(names)) names = o;
        }
        Map<String, Integer> index = new LinkedHashMap<>();
        List<Panel> read = new ArrayList<>();
        for (String n : names) {
            index.put(n, read.size());
            read.add(panel(n, panels.get(n), 1 / unitsInMetre, absolute));
        }
        List<Piece> pieces = layout(read);
        List<Seam> seams = new ArrayList<>();
        JsonNode stitches = pat.path("stitches");
        if (!stitches.isMissingNode() && !stitches.isArray()) throw new BadInputException(file + ": pattern.stitches", "is not a list");
        for (int k = 0; k < stitches.size(); k++) stitch(k, stitches.get(k), index, read, seams);
        Pattern pattern;
        try {
            pattern = new Pattern(pieces, seams, List.of());
        } catch (IllegalArgumentException e) {
            throw new BadInputException(file + ": pattern.stitches", e.getMessage());
        }
        double s = 1 / unitsInMetre;
        List<double[]> maps = new ArrayList<>();
        for (int i = 0; i < names.size(); i++) maps.add(new double[] {s, 0, 0, 0, s, 0});
        return new ImportedPattern(pattern, names, maps);
    }

    private Panel panel(String name, JsonNode p, double scale, boolean absolute) {
        String where = file + ": panel '" + name + "'";
        JsonNode vs = p.path("vertices"), es = p.path("edges");
        if (!vs.isArray() || vs.size() < 3) throw new BadInputException(where, "needs at least 3 vertices");
        if (!es.isArray() || es.size() < 2) throw new BadInputException(where, "needs at least 2 edges");
        double[] v = new double[2 * vs.size()];
        for (int i = 0; i < vs.size(); i++) {
            double[] xy = pair(vs.get(i), where + " vertex " + i);
            v[2 * i] = xy[0] * scale;
            v[2 * i + 1] = xy[1] * scale;
        }
        Panel out = new Panel();
        out.firstEdge = new int[es.size() + 1];
        out.cuts = new double[es.size()][];
        List<Edge> edges = new ArrayList<>();
        int prevEnd = -1, firstStart = -1;
        for (int i = 0; i < es.size(); i++) {
            String ew = where + " edge " + i;
            JsonNode e = es.get(i);
            JsonNode ends = e.path("endpoints");
            if (!ends.isArray() || ends.size() != 2 || !ends.get(0).canConvertToInt() || !ends.get(1).canConvertToInt()) {
                throw new BadInputException(ew, "endpoints must be two vertex indices");
            }
            int a = ends.get(0).asInt(), b = ends.get(1).asInt();
            if (a < 0 || b < 0 || a >= vs.size() || b >= vs.size()) throw new BadInputException(ew, "endpoint out of range 0.." + (vs.size() - 1));
            if (a == b) throw new BadInputException(ew, "starts and ends at vertex " + a);
            if (i == 0) firstStart = a;
            else if (a != prevEnd) throw new BadInputException(ew, "starts at vertex " + a + ", not where edge " + (i - 1) + " ends (" + prevEnd + ")");
            prevEnd = b;
            out.firstEdge[i] = edges.size();
            List<Edge> made = edge(v[2 * a], v[2 * a + 1], v[2 * b], v[2 * b + 1], e.path("curvature"), scale, absolute, ew);
            edges.addAll(made);
            double[] c = new double[made.size() + 1];
            double total = 0;
            for (int k = 0; k < made.size(); k++) c[k + 1] = total += made.get(k).length();
            for (int k = 1; k <= made.size(); k++) c[k] /= total;
            out.cuts[i] = c;
        }
        out.firstEdge[es.size()] = edges.size();
        if (prevEnd != firstStart) throw new BadInputException(where, "edge loop does not close (last edge ends at vertex " + prevEnd + ")");
        Outline outline = new Outline(edges);
        OutlineValidator.require(outline, where);
        Placement3D place = new Placement3D(
                triple(p.path("translation"), where + " translation", 0) * scale, triple(p.path("translation"), where + " translation", 1) * scale,
                triple(p.path("translation"), where + " translation", 2) * scale,
                triple(p.path("rotation"), where + " rotation", 0), triple(p.path("rotation"), where + " rotation", 1),
                triple(p.path("rotation"), where + " rotation", 2));
        // the outer side is where the loop's right-hand normal points: clockwise loops face -z
        out.piece = new Piece(name, outline, 0, 0, 0, !outline.isCounterClockwise(), null, null, place);
        return out;
    }

    private static List<Edge> edge(double x0, double y0, double x1, double y1, JsonNode curv, double scale, boolean absolute, String where) {
        if (curv.isMissingNode() || curv.isNull()) return List.of(Edge.line(x0, y0, x1, y1));
        String type = curv.path("type").asText("");
        JsonNode params = curv.path("params");
        if (!params.isArray()) throw new BadInputException(where, "curvature has no params list");
        switch (type) {
            case "quadratic": {
                if (params.size() != 1) throw new BadInputException(where, "quadratic curvature needs 1 control point, got " + params.size());
                double[] q = control(params.get(0), x0, y0, x1, y1, scale, absolute, where);
                return List.of(Edge.quadratic(x0, y0, q[0], q[1], x1, y1));
            }
            case "cubic": {
                if (params.size() != 2) throw new BadInputException(where, "cubic curvature needs 2 control points, got " + params.size());
                double[] c1 = control(params.get(0), x0, y0, x1, y1, scale, absolute, where);
                double[] c2 = control(params.get(1), x0, y0, x1, y1, scale, absolute, where);
                return List.of(Edge.cubic(x0, y0, c1[0], c1[1], c2[0], c2[1], x1, y1));
            }
            case "circle": {
                if (params.size() != 3 || !params.get(0).isNumber()) {
                    throw new BadInputException(where, "circle curvature needs [radius, large_arc, sweep]");
                }
                double r = params.get(0).asDouble() * scale;
                if (!(r > 0) || !Double.isFinite(r)) throw new BadInputException(where, "circle radius must be positive");
                return ArcCubics.toCubics(x0, y0, r, r, 0, params.get(1).asInt() != 0, params.get(2).asInt() != 0, x1, y1);
            }
            default:
                throw new BadInputException(where, "unsupported curvature type '" + type + "' (quadratic, cubic or circle)");
        }
    }

    /** A control point: relative to the edge (GarmentCode's rel_to_abs_2d) or absolute in panel units. */
    private static double[] control(JsonNode n, double x0, double y0, double x1, double y1, double scale, boolean absolute, String where) {
        double[] c = pair(n, where + " control point");
        if (absolute) return new double[] {c[0] * scale, c[1] * scale};
        double ex = x1 - x0, ey = y1 - y0;
        return new double[] {x0 + c[0] * ex - c[1] * ey, y0 + c[0] * ey + c[1] * ex};
    }

    private static double[] pair(JsonNode n, String where) {
        if (!n.isArray() || n.size() != 2 || !n.get(0).isNumber() || !n.get(1).isNumber()) {
            throw new BadInputException(where, "must be a pair of numbers");
        }
        double x = n.get(0).asDouble(), y = n.get(1).asDouble();
        if (!Double.isFinite(x) || !Double.isFinite(y)) throw new BadInputException(where, "must be finite");
        return new double[] {x, y};
    }

    private static double triple(JsonNode n, String where, int k) {
        if (n.isMissingNode()) return 0;
        if (!n.isArray() || n.size() != 3 || !n.get(k).isNumber()) throw new BadInputException(where, "must be three numbers");
        return n.get(k).asDouble();
    }

    private void stitch(int k, JsonNode s, Map<String, Integer> index, List<Panel> panels, List<Seam> out) {
        String where = file + ": stitch " + k;
        if (!s.isArray() || s.size() != 2) throw new BadInputException(where, "must pair exactly two panel edges");
        int[] pa = new int[2], ea = new int[2];
        for (int side = 0; side < 2; side++) {
            JsonNode e = s.get(side);
            String panel = e.path("panel").asText(null);
            if (panel == null || !index.containsKey(panel)) throw new BadInputException(where, "names unknown panel '" + panel + "'");
            pa[side] = index.get(panel);
            int n = panels.get(pa[side]).cuts.length;
            if (!e.path("edge").canConvertToInt() || e.path("edge").asInt() < 0 || e.path("edge").asInt() >= n) {
                throw new BadInputException(where, "edge of panel '" + panel + "' must be an index in 0.." + (n - 1));
            }
            ea[side] = e.path("edge").asInt();
        }
        if (pa[0] == pa[1] && ea[0] == ea[1]) throw new BadInputException(where, "sews an edge to itself");
        Piece a = panels.get(pa[0]).piece, b = panels.get(pa[1]).piece;
        // loops seen from the outer side both run counter-clockwise: an untwisted seam joins start to end
        boolean frontCcwA = a.outline().isCounterClockwise() != a.flipped();
        boolean frontCcwB = b.outline().isCounterClockwise() != b.flipped();
        boolean reversed = frontCcwA == frontCcwB;
        split(panels.get(pa[0]), pa[0], ea[0], panels.get(pa[1]), pa[1], ea[1], reversed, out);
    }

    /** Emits one seam per stretch where neither side changes edge (circle arcs may span several edges). */
    private static void split(Panel a, int pa, int ga, Panel b, int pb, int gb, boolean reversed, List<Seam> out) {
        double[] ca = a.cuts[ga], cb = b.cuts[gb];
        double[] cuts = new double[ca.length + cb.length];
        int n = 0;
        for (double c : ca) cuts[n++] = c;
        for (double c : cb) cuts[n++] = reversed ? 1 - c : c;
        Arrays.sort(cuts);
        double prev = 0;
        for (int i = 0; i < n; i++) {
            double q = cuts[i];
            if (q - prev < 1e-9) continue;
            double ub0 = reversed ? 1 - q : prev, ub1 = reversed ? 1 - prev : q;
            int ka = stretch(ca, prev, q), kb = stretch(cb, ub0, ub1);
            out.add(new Seam(pa, a.firstEdge[ga] + ka, local(ca, ka, prev), local(ca, ka, q),
                    pb, b.firstEdge[gb] + kb, local(cb, kb, ub0), local(cb, kb, ub1), reversed));
            prev = q;
        }
    }

    private static int stretch(double[] cuts, double from, double to) {
        double mid = 0.5 * (from + to);
        for (int k = 0; k < cuts.length - 1; k++) if (mid <= cuts[k + 1]) return k;
        return cuts.length - 2;
    }

    private static double local(double[] cuts, int k, double f) {
        double t = (f - cuts[k]) / (cuts[k + 1] - cuts[k]);
        return Math.max(0, Math.min(1, Math.abs(t) < 1e-9 ? 0 : Math.abs(t - 1) < 1e-9 ? 1 : t));
    }

    /**
     * Front panels at their 3D x, y (and z rotation), each moved out sideways, 2 cm at a time, until it
     * keeps {@link #PIECE_GAP} from those placed before it (nearest the centre line first); panels behind
     * likewise, then moved down below the front row (a second row keeps the layout about as tall as wide,
     * so that fitting the view shows the pieces large enough to read).
     */
    private static List<Piece> layout(List<Panel> panels) {
        for (Panel p : panels) {
            Placement3D q = p.piece.placement3d().orElseThrow();
            p.piece = p.piece.withLayout(q.tx(), q.ty(), Math.toRadians(q.rz()));
        }
        separate(panels, true);
        separate(panels, false);
        double frontMinY = Double.MAX_VALUE, backMaxY = -Double.MAX_VALUE;
        double[] box = new double[4];
        for (Panel p : panels) {
            layoutBounds(p.piece, box);
            if (p.piece.placement3d().orElseThrow().tz() >= 0) frontMinY = Math.min(frontMinY, box[1]);
            else backMaxY = Math.max(backMaxY, box[3]);
        }
        double shift = frontMinY < Double.MAX_VALUE && backMaxY > -Double.MAX_VALUE ? frontMinY - backMaxY - LAYOUT_GAP : 0;
        List<Piece> out = new ArrayList<>();
        for (Panel p : panels) {
            Piece q = p.piece;
            if (q.placement3d().orElseThrow().tz() < 0) q = q.withLayout(q.tx(), q.ty() + shift, q.rotation());
            p.piece = q;
            out.add(q);
        }
        return out;
    }

    private static void separate(List<Panel> panels, boolean front) {
        GeometryFactory gf = new GeometryFactory();
        List<Panel> group = new ArrayList<>();
        for (Panel p : panels) if ((p.piece.placement3d().orElseThrow().tz() >= 0) == front) group.add(p);
        group.sort(Comparator.comparingDouble((Panel p) -> Math.abs(p.piece.tx())));
        List<Geometry> placed = new ArrayList<>();
        for (Panel p : group) {
            double dir = p.piece.tx() >= 0 ? 1 : -1;
            Geometry g = layoutPolygon(p.piece, gf);
            for (int step = 0; step < 100 && tooNear(g, placed); step++) {
                p.piece = p.piece.withLayout(p.piece.tx() + dir * 0.02, p.piece.ty(), p.piece.rotation());
                g = layoutPolygon(p.piece, gf);
            }
            placed.add(g);
        }
    }

    /** Whether g comes nearer than {@link #PIECE_GAP} to one placed (pieces edge to edge would share their outlines). */
    private static boolean tooNear(Geometry g, List<Geometry> placed) {
        for (Geometry o : placed) if (g.isWithinDistance(o, PIECE_GAP - 1e-9)) return true;
        return false;
    }

    private static Geometry layoutPolygon(Piece p, GeometryFactory gf) {
        double[] xy = p.outline().densify(0.02, 8), l = new double[2];
        for (int i = 0; i < xy.length; i += 2) {
            p.toLayout(xy[i], xy[i + 1], l);
            xy[i] = l[0];
            xy[i + 1] = l[1];
        }
        Coordinate[] c = new Coordinate[xy.length / 2 + 1];
        for (int i = 0; i < xy.length / 2; i++) c[i] = new Coordinate(xy[2 * i], xy[2 * i + 1]);
        c[c.length - 1] = c[0].copy();
        return gf.createPolygon(c);
    }

    private static void layoutBounds(Piece p, double[] box) {
        double[] xy = p.outline().densify(Double.MAX_VALUE, 8), l = new double[2];
        box[0] = box[1] = Double.MAX_VALUE;
        box[2] = box[3] = -Double.MAX_VALUE;
        for (int i = 0; i < xy.length; i += 2) {
            p.toLayout(xy[i], xy[i + 1], l);
            box[0] = Math.min(box[0], l[0]);
            box[1] = Math.min(box[1], l[1]);
            box[2] = Math.max(box[2], l[0]);
            box[3] = Math.max(box[3], l[1]);
        }
    }
}
