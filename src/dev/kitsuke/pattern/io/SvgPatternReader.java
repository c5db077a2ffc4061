package dev.kitsuke.pattern.io;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.FoldUnfolder;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.OutlineValidator;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Segment2D;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import org.apache.batik.parser.ParseException;
import org.apache.batik.parser.PathParser;
import org.apache.batik.parser.PointsHandler;
import org.apache.batik.parser.PointsParser;
import org.joml.Matrix3x2d;
import org.joml.Vector2d;
import org.w3c.dom.Element;
import org.w3c.dom.NamedNodeMap;
import org.w3c.dom.Node;
import org.w3c.dom.NodeList;

/**
 * Reads a sewing pattern from SVG. Units come from the root's {@code width}/{@code height} and
 * {@code viewBox} (mm, cm, in, pt, pc, px at 96 dpi; no size: px); the y axis is turned to point up.
 * <ul>
 * <li>Any SVG: every closed subpath of every {@code path}, every {@code polygon} and every {@code rect}
 *     (corners kept square) outside {@code defs} and markers is a piece,
 *     named by the path's {@code id}, placed in the layout where the drawing has it, its frame centred on
 *     its bounding box.</li>
 * <li>FreeSewing output (root attribute {@code freesewing}): each part group ({@code id} with
 *     {@code -part-}) gives its {@code fabric} path (the stitching line; {@code fabric sa}, the cutting
 *     line, is skipped), with every group transform applied. The frame is the part's own, in metres, y up.
 *     A part with a cut-on-fold annotation is cut on its x = 0 line: unfolded into the whole piece unless
 *     asked not to (then the fold is kept as {@link Piece#fold()}). A part marked "cut 2 mirrored" gives a
 *     second, mirrored piece unless asked not to. The grain line annotation becomes {@link Piece#grain()}.
 *     Pieces are laid out in a row.</li>
 * </ul>
 * Outlines are made counter-clockwise, fronts facing the viewer. A plain SVG gives the strokes and seams
 * marked as {@link SvgPatternWriter} marks them ({@link SvgMarkReader}); FreeSewing's holds no seams.
 * {@link #readImported} also gives each piece's path id and its map from document user units (the
 * root's {@code viewBox} coordinates, y down) to the piece's frame.
 */
public final class SvgPatternReader {
    /**
     * @param unfold    unfold FreeSewing parts cut on the fold into whole pieces
     * @param cutCopies make the extra pieces FreeSewing's "cut 2" asks for
     */
    public record Options(boolean unfold, boolean cutCopies) {
        /** Unfold, and make cut copies. */
        public static final Options DEFAULT = new Options(true, true);
    }

    private static final Set<String> HIDDEN = Set.of("defs", "marker", "symbol", "clipPath", "mask", "pattern",
            "linearGradient", "radialGradient", "filter", "style", "script", "metadata", "title", "desc", "text",
            "foreignObject");
    private static final double GAP = 0.05;

    private final String name;
    private final Options options;
    private final List<Piece> pieces = new ArrayList<>();
    private final List<String> sources = new ArrayList<>();
    private final List<double[]> maps = new ArrayList<>();
    /** For each piece, the data-name of its group (as SvgPatternWriter writes), or null. */
    private final List<String> groups = new ArrayList<>();
    private final List<SvgMarkReader.Mark> strokeMarks = new ArrayList<>(), seamMarks = new ArrayList<>();
    /** Document user units to metres, y up. */
    private Matrix3x2d doc;
    private int pathCount;

    private SvgPatternReader(String name, Options options) {
        this.name = name;
        this.options = options;
    }

    /**
     * @param file an SVG file
     * @return the pattern, with default options
     */
    public static Pattern read(Path file) {
        return read(file, Options.DEFAULT);
    }

    /**
     * @param file    an SVG file
     * @param options what to do with FreeSewing annotations
     * @return the pattern
     * @throws BadInputException when the file cannot be read or used
     */
    public static Pattern read(Path file, Options options) {
        return readImported(file, options).pattern();
    }

    /**
     * Reads a pattern with each piece's path id and its map from document user units to the piece frame.
     *
     * @param file    an SVG file
     * @param options what to do with FreeSewing annotations
     * @return the pattern and its ties to the file
     * @throws BadInputException when the file cannot be read or used
     */
    public static ImportedPattern readImported(Path file, Options options) {
        return readImported(FileFaults.readAll(file), file.getFileName().toString(), options);
    }

    /**
     * @param bytes   the SVG document
     * @param name    the file name, for messages
     * @param options what to do with FreeSewing annotations
     * @return the pattern
     * @throws BadInputException when the document cannot be used
     */
    public static Pattern read(byte[] bytes, String name, Options options) {
        return readImported(bytes, name, options).pattern();
    }

    /**
     * @param bytes   the SVG document
     * @param name    the file name, for messages
     * @param options what to do with FreeSewing annotations
     * @return the pattern and its ties to the file
     * @throws BadInputException when the document cannot be used
     */
    public static ImportedPattern readImported(byte[] bytes, String name, Options options) {
        Element root = XmlDocuments.parse(bytes, name).getDocumentElement();
        if (!"svg".equals(local(root))) throw new BadInputException(name, "root element is <" + local(root) + ">, not <svg>");
        SvgPatternReader r = new SvgPatternReader(name, options);
        r.doc = r.documentTransform(root);
        boolean freesewing = root.hasAttribute("freesewing") || classes(root).contains("freesewing");
        r.walk(root, r.doc, freesewing);
        if (r.pieces.isEmpty()) {
            throw new BadInputException(name, freesewing ? "no FreeSewing part with a fabric path" : "no closed path");
        }
        if (freesewing) return new ImportedPattern(new Pattern(inRow(r.pieces)), r.sources, r.maps);
        Pattern p = new Pattern(r.pieces, SvgMarkReader.seams(r.seamMarks, r.pieces, r.groups),
                SvgMarkReader.strokes(r.strokeMarks, r.pieces, r.groups));
        return new ImportedPattern(p, r.sources, r.maps);
    }

    /** User units to metres, y up: from viewBox and width/height. */
    private Matrix3x2d documentTransform(Element root) {
        double w = SvgUnits.metres(attr(root, "width"), name + ": <svg width>");
        double h = SvgUnits.metres(attr(root, "height"), name + ": <svg height>");
        String vb = attr(root, "viewBox");
        double sx = SvgUnits.PX, sy = SvgUnits.PX, vx = 0, vy = 0;
        if (vb != null && !vb.isBlank()) {
            String[] t = vb.strip().split("[\\s,]+");
            double[] v = new double[4];
            try {
                if (t.length != 4) throw new NumberFormatException();
                for (int i = 0; i < 4; i++) v[i] = Double.parseDouble(t[i]);
            } catch (NumberFormatException e) {
                throw new BadInputException(name + ": <svg viewBox>", "needs four numbers, got \"" + SvgTransforms.abbreviate(vb) + "\"");
            }
            if (!(v[2] > 0 && v[3] > 0)) throw new BadInputException(name + ": <svg viewBox>", "width and height must be positive");
            vx = v[0];
            vy = v[1];
            if (!Double.isNaN(w)) sx = w / v[2];
            if (!Double.isNaN(h)) sy = h / v[3];
            if (Double.isNaN(w) && !Double.isNaN(h)) sx = sy;
            if (Double.isNaN(h) && !Double.isNaN(w)) sy = sx;
        }
        return new Matrix3x2d().scale(sx, -sy).translate(-vx, -vy);
    }

    private void walk(Element el, Matrix3x2d ctm, boolean freesewing) {
        for (Node n = el.getFirstChild(); n != null; n = n.getNextSibling()) {
            if (!(n instanceof Element)) continue;
            Element c = (Element) n;
            String tag = local(c);
            if (HIDDEN.contains(tag)) continue;
            Matrix3x2d m = new Matrix3x2d(ctm).mul(SvgTransforms.parse(attr(c, "transform"), where(c), new Matrix3x2d()));
            if (freesewing && "g".equals(tag) && attr(c, "id") != null && attr(c, "id").contains("-part-")) {
                try {
                    freesewingPart(c, m);
                } catch (IllegalArgumentException e) {
                    throw new BadInputException(where(c), "coordinates out of range (" + e.getMessage() + ")");
                }
            } else if ("g".equals(tag) || "svg".equals(tag)) {
                walk(c, m, freesewing);
            } else if (("path".equals(tag) || "polygon".equals(tag) || "rect".equals(tag)) && !freesewing) {
                try {
                    plainPath(c, m);
                    mark(c, m);
                } catch (IllegalArgumentException e) {
                    // a coordinate or transform so large that the geometry is no longer finite
                    throw new BadInputException(where(c), "coordinates out of range (" + e.getMessage() + ")");
                }
            }
        }
    }

    private void plainPath(Element path, Matrix3x2d m) {
        pathCount++;
        List<SvgPathBuilder.Subpath> subs = parsePath(path);
        String base = attr(path, "id") != null ? attr(path, "id") : "path " + pathCount;
        List<SvgPathBuilder.Subpath> closed = new ArrayList<>();
        for (SvgPathBuilder.Subpath s : subs) if (isClosed(s)) closed.add(s);
        for (int k = 0; k < closed.size(); k++) {
            String pieceName = closed.size() > 1 ? base + " #" + (k + 1) : base;
            Outline o = outline(closed.get(k).edges, m, where(path));
            // centre the frame on the bounding box; the layout keeps the drawing's placement
            double[] bb = bounds(o);
            double cx = 0.5 * (bb[0] + bb[2]), cy = 0.5 * (bb[1] + bb[3]);
            o = o.transformed(new double[] {1, 0, -cx, 0, 1, -cy});
            // a group marked data-flipped (as SvgPatternWriter writes) shows the piece's back
            boolean flipped = path.getParentNode() instanceof Element && "true".equals(((Element) path.getParentNode()).getAttribute("data-flipped"));
            pieces.add(new Piece(pieceName, ccw(o, where(path))).withLayout(cx, cy, 0).withFlipped(flipped));
            groups.add(groupName(path));
            sources.add(attr(path, "id"));
            maps.add(ImportedPattern.compose(new double[] {1, 0, -cx, 0, 1, -cy}, affine(doc)));
        }
    }

    /** Notes a stroke or a seam as SvgPatternWriter marks them ({@link SvgMarkReader}); old seam lines without their data are left out. */
    private void mark(Element path, Matrix3x2d m) {
        Set<String> cls = classes(path);
        boolean stroke = cls.contains("stroke"), seam = cls.contains("seam") && path.hasAttribute("data-piece-a");
        if (!stroke && !seam) return;
        Map<String, String> data = new HashMap<>();
        NamedNodeMap attrs = path.getAttributes();
        for (int i = 0; i < attrs.getLength(); i++) {
            String a = attrs.item(i).getNodeName();
            if (a.startsWith("data-")) data.put(a.substring(5), attrs.item(i).getNodeValue());
        }
        (stroke ? strokeMarks : seamMarks).add(new SvgMarkReader.Mark(data, groupName(path), SvgMarkReader.points(parsePath(path), affine(m)), where(path)));
    }

    /** The data-name of the group holding a path (as SvgPatternWriter writes a piece's group), or null. */
    private static String groupName(Element path) {
        return path.getParentNode() instanceof Element g && g.hasAttribute("data-name") ? g.getAttribute("data-name") : null;
    }

    private void freesewingPart(Element part, Matrix3x2d m) {
        String id = attr(part, "id");
        String partName = id.substring(id.indexOf("-part-") + "-part-".length());
        List<Element> fabric = new ArrayList<>();
        Segment2D foldLine = null, grainLine = null;
        int cut = 1;
        boolean mirrored = false;
        for (Element p : descendants(part, "path")) {
            Set<String> cls = classes(p);
            String markers = (attr(p, "marker-start") + " " + attr(p, "marker-end")).toLowerCase(Locale.ROOT);
            if (cls.contains("fabric") && !cls.contains("sa")) fabric.add(p);
            else if (markers.contains("cutonfold")) foldLine = annotationSpan(p, true);
            else if (markers.contains("grainline")) grainLine = annotationSpan(p, false);
        }
        for (Element t : descendants(part, "tspan")) {
            String s = t.getTextContent();
            int i = s.indexOf("plugin-annotations:cut,");
            if (i < 0) continue;
            String[] f = s.substring(i).split(",");
            try {
                cut = Math.max(1, Integer.parseInt(f[1].strip()));
            } catch (NumberFormatException | ArrayIndexOutOfBoundsException e) {
                throw new BadInputException(name + ": part '" + partName + "'", "cut annotation without a count");
            }
            mirrored = s.contains("plugin-annotations:mirrored");
        }
        if (fabric.isEmpty()) return;
        Vector2d origin = m.transformPosition(new Vector2d(0, 0));
        Matrix3x2d linear = new Matrix3x2d(m).setTranslation(0, 0);
        double[] lin = affine(linear);
        for (int k = 0; k < fabric.size(); k++) {
            Element p = fabric.get(k);
            String where = where(p);
            Matrix3x2d own = SvgTransforms.parse(attr(p, "transform"), where, new Matrix3x2d());
            List<SvgPathBuilder.Subpath> subs = parsePath(p);
            SvgPathBuilder.Subpath s = null;
            for (SvgPathBuilder.Subpath x : subs) if (isClosed(x)) { s = x; break; }
            if (s == null) throw new BadInputException(where, "fabric path of part '" + partName + "' is not closed");
            Outline local = outline(s.edges, own, where);
            Segment2D fold = null, grain = grainLine == null ? null : mapSegment(grainLine, lin);
            if (foldLine != null) {
                if (options.unfold()) {
                    try {
                        local = FoldUnfolder.unfold(local, 1e-3 * Math.max(1, Math.abs(bounds(local)[3] - bounds(local)[1])));
                    } catch (IllegalArgumentException e) {
                        throw new BadInputException(where, "part '" + partName + "' is cut on the fold but " + e.getMessage());
                    }
                } else {
                    fold = mapSegment(foldLine, lin);
                }
                grain = mapSegment(foldLine, lin);
            }
            Outline o = ccw(local.transformed(lin), where);
            String pieceName = fabric.size() > 1 ? partName + " " + (k + 1) : partName;
            Piece piece = new Piece(pieceName, o, origin.x, origin.y, 0, false, fold, grain, null);
            pieces.add(piece);
            // the part's frame is the drawing's, moved so that the part's origin is at 0
            double[] fileToPiece = ImportedPattern.compose(new double[] {1, 0, -origin.x, 0, 1, -origin.y}, affine(doc));
            sources.add(attr(p, "id"));
            maps.add(fileToPiece);
            if (options.cutCopies()) {
                for (int c = 2; c <= cut; c++) {
                    Outline copy = mirrored ? ccw(o.transformed(new double[] {-1, 0, 0, 0, 1, 0}), where) : o;
                    Segment2D g = grain == null || !mirrored ? grain : new Segment2D(-grain.x0(), grain.y0(), -grain.x1(), grain.y1());
                    Segment2D fl = fold == null || !mirrored ? fold : new Segment2D(-fold.x0(), fold.y0(), -fold.x1(), fold.y1());
                    pieces.add(new Piece(pieceName + (mirrored ? " mirrored" : "") + (cut > 2 || !mirrored ? " " + c : ""),
                            copy, origin.x, origin.y, 0, false, fl, g, null));
                    sources.add(attr(p, "id"));
                    maps.add(mirrored ? ImportedPattern.compose(new double[] {-1, 0, 0, 0, 1, 0}, fileToPiece) : fileToPiece);
                }
            }
        }
    }

    /** The first and last point of an annotation path; on the fold (x = 0) for a cut-on-fold mark. */
    private Segment2D annotationSpan(Element p, boolean onFold) {
        List<SvgPathBuilder.Subpath> subs = parsePath(p);
        List<Edge> all = new ArrayList<>();
        for (SvgPathBuilder.Subpath s : subs) all.addAll(s.edges);
        if (all.isEmpty()) return null;
        Edge a = all.get(0), b = all.get(all.size() - 1);
        return onFold ? new Segment2D(0, a.y0(), 0, b.y1()) : new Segment2D(a.x0(), a.y0(), b.x1(), b.y1());
    }

    private static Segment2D mapSegment(Segment2D s, double[] m) {
        return new Segment2D(m[0] * s.x0() + m[1] * s.y0() + m[2], m[3] * s.x0() + m[4] * s.y0() + m[5],
                m[0] * s.x1() + m[1] * s.y1() + m[2], m[3] * s.x1() + m[4] * s.y1() + m[5]);
    }

    /** Subpaths of a {@code path}, or the one closed loop of a {@code polygon} or (square-cornered) {@code rect}. */
    private List<SvgPathBuilder.Subpath> parsePath(Element path) {
        SvgPathBuilder b = new SvgPathBuilder();
        String tag = local(path);
        if ("rect".equals(tag)) {
            double x = number(path, "x", 0), y = number(path, "y", 0), w = number(path, "width", -1), h = number(path, "height", -1);
            if (!(w > 0 && h > 0)) throw new BadInputException(where(path), "rect needs a positive width and height");
            b.movetoAbs((float) x, (float) y);
            b.linetoAbs((float) (x + w), (float) y);
            b.linetoAbs((float) (x + w), (float) (y + h));
            b.linetoAbs((float) x, (float) (y + h));
            b.closePath();
            return b.subpaths;
        }
        String attrName = "polygon".equals(tag) ? "points" : "d";
        String d = attr(path, attrName);
        if (d == null || d.isBlank()) throw new BadInputException(where(path), tag + " has no " + attrName + " attribute");
        try {
            if ("polygon".equals(tag)) {
                PointsParser p = new PointsParser();
                boolean[] first = {true};
                p.setPointsHandler(new PointsHandler() {
                    @Override public void startPoints() { }
                    @Override public void endPoints() { b.closePath(); }

                    @Override
                    public void point(float x, float y) {
                        if (first[0]) b.movetoAbs(x, y);
                        else b.linetoAbs(x, y);
                        first[0] = false;
                    }
                });
                p.parse(d);
            } else {
                PathParser p = new PathParser();
                p.setPathHandler(b);
                p.parse(d);
            }
        } catch (ParseException e) {
            throw new BadInputException(where(path), "bad " + (attrName.equals("d") ? "path data" : "points") + " \"" + SvgTransforms.abbreviate(d) + "\"");
        }
        return b.subpaths;
    }

    private double number(Element e, String a, double absent) {
        String v = attr(e, a);
        if (v == null || v.isBlank()) return absent;
        try {
            double d = Double.parseDouble(v.strip());
            if (Double.isFinite(d)) return d;
        } catch (NumberFormatException ignored) {
            // reported below
        }
        throw new BadInputException(where(e), a + " must be a number in user units, got \"" + SvgTransforms.abbreviate(v) + "\"");
    }

    private static boolean isClosed(SvgPathBuilder.Subpath s) {
        if (s.edges.isEmpty()) return false;
        if (s.closed) return true;
        Edge a = s.edges.get(0), b = s.edges.get(s.edges.size() - 1);
        return a.x0() == b.x1() && a.y0() == b.y1();
    }

    private static Outline outline(List<Edge> edges, Matrix3x2d m, String where) {
        double[] a = affine(m);
        List<Edge> es = new ArrayList<>(edges.size());
        for (Edge e : edges) es.add(e.transformed(a));
        try {
            return new Outline(es);
        } catch (IllegalArgumentException e) {
            throw new BadInputException(where, "outline is not closed");
        }
    }

    private static Outline ccw(Outline o, String where) {
        OutlineValidator.require(o, where);
        return o.isCounterClockwise() ? o : o.reversed();
    }

    private static double[] affine(Matrix3x2d m) {
        return new double[] {m.m00, m.m10, m.m20, m.m01, m.m11, m.m21};
    }

    private static double[] bounds(Outline o) {
        double[] xy = o.densify(Double.MAX_VALUE, 16);
        double[] b = {Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        for (int i = 0; i < xy.length; i += 2) {
            b[0] = Math.min(b[0], xy[i]);
            b[1] = Math.min(b[1], xy[i + 1]);
            b[2] = Math.max(b[2], xy[i]);
            b[3] = Math.max(b[3], xy[i + 1]);
        }
        return b;
    }

    /** Places pieces left to right in their drawing order of x, 5 cm apart, keeping their heights. */
    private static List<Piece> inRow(List<Piece> in) {
        Integer[] order = new Integer[in.size()];
        for (int i = 0; i < order.length; i++) order[i] = i;
        Arrays.sort(order, (a, b) -> Double.compare(in.get(a).tx(), in.get(b).tx()));
        Piece[] out = new Piece[in.size()];
        double cursor = Double.NaN;
        for (int i : order) {
            Piece p = in.get(i);
            double[] bb = bounds(p.outline());
            if (Double.isNaN(cursor)) cursor = p.tx() + bb[0];
            out[i] = p.withLayout(cursor - bb[0], p.ty(), 0);
            cursor += bb[2] - bb[0] + GAP;
        }
        return List.of(out);
    }

    private String where(Element e) {
        String id = attr(e, "id");
        return name + ": <" + local(e) + (id != null ? " id=\"" + id + "\"" : "") + ">";
    }

    private static List<Element> descendants(Element root, String tag) {
        NodeList nl = root.getElementsByTagNameNS("*", tag);
        List<Element> out = new ArrayList<>(nl.getLength());
        for (int i = 0; i < nl.getLength(); i++) out.add((Element) nl.item(i));
        return out;
    }

    private static String local(Element e) {
        return e.getLocalName() != null ? e.getLocalName() : e.getTagName();
    }

    private static String attr(Element e, String a) {
        return e.hasAttribute(a) ? e.getAttribute(a) : null;
    }

    private static Set<String> classes(Element e) {
        String c = attr(e, "class");
        return c == null || c.isBlank() ? Set.of() : new HashSet<>(Arrays.asList(c.strip().split("\\s+")));
    }
}
