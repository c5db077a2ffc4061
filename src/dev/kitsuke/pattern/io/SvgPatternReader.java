package dev.kitsuke.pattern.io;

import static dev.kitsuke.pattern.io.SvgDom.attr;
import static dev.kitsuke.pattern.io.SvgDom.classes;
import static dev.kitsuke.pattern.io.SvgDom.local;
import static dev.kitsuke.pattern.io.SvgShapes.affine;
import static dev.kitsuke.pattern.io.SvgShapes.bounds;
import static dev.kitsuke.pattern.io.SvgShapes.ccw;
import static dev.kitsuke.pattern.io.SvgShapes.isClosed;
import static dev.kitsuke.pattern.io.SvgShapes.outline;
import static dev.kitsuke.pattern.io.SvgShapes.subpaths;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.joml.Matrix3x2d;
import org.w3c.dom.Element;
import org.w3c.dom.NamedNodeMap;
import org.w3c.dom.Node;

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
 *     Pieces are laid out in a row ({@code FreeSewingPartReader}).</li>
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

    private final String name;
    private final List<Piece> pieces = new ArrayList<>();
    private final List<String> sources = new ArrayList<>();
    private final List<double[]> maps = new ArrayList<>();
    /** For each piece, the data-name of its group (as SvgPatternWriter writes), or null. */
    private final List<String> groups = new ArrayList<>();
    private final List<SvgMarkReader.Mark> strokeMarks = new ArrayList<>(), seamMarks = new ArrayList<>();
    /** Document user units to metres, y up. */
    private final Matrix3x2d doc;
    private final FreeSewingPartReader parts;
    private int pathCount;

    private SvgPatternReader(String name, Matrix3x2d doc, Options options) {
        this.name = name;
        this.doc = doc;
        parts = new FreeSewingPartReader(name, options, doc, pieces, sources, maps);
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
        SvgPatternReader r = new SvgPatternReader(name, documentTransform(root, name), options);
        boolean freesewing = root.hasAttribute("freesewing") || classes(root).contains("freesewing");
        r.walk(root, r.doc, freesewing);
        if (r.pieces.isEmpty()) {
            throw new BadInputException(name, freesewing ? "no FreeSewing part with a fabric path" : "no closed path");
        }
        if (freesewing) return new ImportedPattern(new Pattern(FreeSewingPartReader.inRow(r.pieces)), r.sources, r.maps);
        Pattern p = new Pattern(r.pieces, SvgMarkReader.seams(r.seamMarks, r.pieces, r.groups),
                SvgMarkReader.strokes(r.strokeMarks, r.pieces, r.groups));
        return new ImportedPattern(p, r.sources, r.maps);
    }

    /** User units to metres, y up: from viewBox and width/height. */
    private static Matrix3x2d documentTransform(Element root, String name) {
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
                    parts.read(c, m);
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
        List<SvgPathBuilder.Subpath> subs = subpaths(path, where(path));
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
        (stroke ? strokeMarks : seamMarks).add(new SvgMarkReader.Mark(data, groupName(path), SvgMarkReader.points(subpaths(path, where(path)), affine(m)), where(path)));
    }

    /** The data-name of the group holding a path (as SvgPatternWriter writes a piece's group), or null. */
    private static String groupName(Element path) {
        return path.getParentNode() instanceof Element g && g.hasAttribute("data-name") ? g.getAttribute("data-name") : null;
    }

    private String where(Element e) {
        return SvgDom.where(name, e);
    }
}
