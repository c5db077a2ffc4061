package dev.kitsuke.pattern.io;

import static dev.kitsuke.pattern.io.SvgDom.attr;
import static dev.kitsuke.pattern.io.SvgDom.local;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.OutlineValidator;
import java.util.ArrayList;
import java.util.List;
import org.apache.batik.parser.ParseException;
import org.apache.batik.parser.PathParser;
import org.apache.batik.parser.PointsHandler;
import org.apache.batik.parser.PointsParser;
import org.joml.Matrix3x2d;
import org.w3c.dom.Element;

/**
 * The geometry of SVG shapes for the readers: the subpaths of a {@code path}, {@code polygon} or
 * {@code rect}, closed outlines made from them through a transform and turned counter-clockwise, and
 * their bounds.
 */
final class SvgShapes {
    private SvgShapes() {
    }

    /** Subpaths of a {@code path}, or the one closed loop of a {@code polygon} or (square-cornered) {@code rect}. */
    static List<SvgPathBuilder.Subpath> subpaths(Element path, String where) {
        SvgPathBuilder b = new SvgPathBuilder();
        String tag = local(path);
        if ("rect".equals(tag)) {
            double x = number(path, "x", 0, where), y = number(path, "y", 0, where), w = number(path, "width", -1, where), h = number(path, "height", -1, where);
            if (!(w > 0 && h > 0)) throw new BadInputException(where, "rect needs a positive width and height");
            b.movetoAbs((float) x, (float) y);
            b.linetoAbs((float) (x + w), (float) y);
            b.linetoAbs((float) (x + w), (float) (y + h));
            b.linetoAbs((float) x, (float) (y + h));
            b.closePath();
            return b.subpaths;
        }
        String attrName = "polygon".equals(tag) ? "points" : "d";
        String d = attr(path, attrName);
        if (d == null || d.isBlank()) throw new BadInputException(where, tag + " has no " + attrName + " attribute");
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
            throw new BadInputException(where, "bad " + (attrName.equals("d") ? "path data" : "points") + " \"" + SvgTransforms.abbreviate(d) + "\"");
        }
        return b.subpaths;
    }

    private static double number(Element e, String a, double absent, String where) {
        String v = attr(e, a);
        if (v == null || v.isBlank()) return absent;
        try {
            double d = Double.parseDouble(v.strip());
            if (Double.isFinite(d)) return d;
        } catch (NumberFormatException ignored) {
            // reported below
        }
        throw new BadInputException(where, a + " must be a number in user units, got \"" + SvgTransforms.abbreviate(v) + "\"");
    }

    static boolean isClosed(SvgPathBuilder.Subpath s) {
        if (s.edges.isEmpty()) return false;
        if (s.closed) return true;
        Edge a = s.edges.get(0), b = s.edges.get(s.edges.size() - 1);
        return a.x0() == b.x1() && a.y0() == b.y1();
    }

    static Outline outline(List<Edge> edges, Matrix3x2d m, String where) {
        double[] a = affine(m);
        List<Edge> es = new ArrayList<>(edges.size());
        for (Edge e : edges) es.add(e.transformed(a));
        try {
            return new Outline(es);
        } catch (IllegalArgumentException e) {
            throw new BadInputException(where, "outline is not closed");
        }
    }

    static Outline ccw(Outline o, String where) {
        OutlineValidator.require(o, where);
        return o.isCounterClockwise() ? o : o.reversed();
    }

    static double[] affine(Matrix3x2d m) {
        return new double[] {m.m00, m.m10, m.m20, m.m01, m.m11, m.m21};
    }

    static double[] bounds(Outline o) {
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
}
