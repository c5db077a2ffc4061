package dev.kitsuke.pattern.io;

import static dev.kitsuke.pattern.io.SvgDom.attr;
import static dev.kitsuke.pattern.io.SvgDom.classes;
import static dev.kitsuke.pattern.io.SvgDom.descendants;
import static dev.kitsuke.pattern.io.SvgShapes.affine;
import static dev.kitsuke.pattern.io.SvgShapes.bounds;
import static dev.kitsuke.pattern.io.SvgShapes.ccw;
import static dev.kitsuke.pattern.io.SvgShapes.isClosed;
import static dev.kitsuke.pattern.io.SvgShapes.outline;
import static dev.kitsuke.pattern.io.SvgShapes.subpaths;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.FoldUnfolder;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Segment2D;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.joml.Matrix3x2d;
import org.joml.Vector2d;
import org.w3c.dom.Element;

/**
 * Reads the part groups of a FreeSewing SVG ({@link SvgPatternReader}): each part's {@code fabric} path
 * (the stitching line; {@code fabric sa}, the cutting line, is skipped) in the part's own frame, metres,
 * y up; a cut-on-fold part unfolded into the whole piece unless asked not to (then the fold is kept as
 * {@link Piece#fold()}); the copies a "cut 2" (mirrored) annotation asks for; the grain line as
 * {@link Piece#grain()}. {@link #inRow} then lays the pieces out in a row.
 */
final class FreeSewingPartReader {
    private static final double GAP = 0.05;

    private final String name;
    private final SvgPatternReader.Options options;
    /** Document user units to metres, y up. */
    private final Matrix3x2d doc;
    private final List<Piece> pieces;
    private final List<String> sources;
    private final List<double[]> maps;

    /**
     * @param name    the file name, for messages
     * @param options what to do with FreeSewing annotations
     * @param doc     document user units to metres, y up
     * @param pieces  receives the pieces
     * @param sources receives each piece's path id
     * @param maps    receives each piece's map from document user units to its frame
     */
    FreeSewingPartReader(String name, SvgPatternReader.Options options, Matrix3x2d doc, List<Piece> pieces, List<String> sources,
                         List<double[]> maps) {
        this.name = name;
        this.options = options;
        this.doc = doc;
        this.pieces = pieces;
        this.sources = sources;
        this.maps = maps;
    }

    /**
     * Reads one part group into the pieces.
     *
     * @param part the group ({@code id} with {@code -part-})
     * @param m    its transform to metres, y up, every group transform above it applied
     * @throws BadInputException when the part cannot be used
     */
    void read(Element part, Matrix3x2d m) {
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
            String where = SvgDom.where(name, p);
            Matrix3x2d own = SvgTransforms.parse(attr(p, "transform"), where, new Matrix3x2d());
            List<SvgPathBuilder.Subpath> subs = subpaths(p, where);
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
        List<SvgPathBuilder.Subpath> subs = subpaths(p, SvgDom.where(name, p));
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

    /** Places pieces left to right in their drawing order of x, 5 cm apart, keeping their heights. */
    static List<Piece> inRow(List<Piece> in) {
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
}
