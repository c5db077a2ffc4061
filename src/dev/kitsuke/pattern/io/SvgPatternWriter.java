package dev.kitsuke.pattern.io;

import dev.kitsuke.io.AtomicFiles;
import dev.kitsuke.pattern.Edge;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.Seam;
import dev.kitsuke.pattern.Segment2D;
import dev.kitsuke.pattern.Stroke2D;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Locale;

/**
 * Writes a pattern as SVG in millimetres, laid out as in the editor (y turned to point down, as SVG
 * draws): one group per piece holding its outline as a closed path (id = the piece's name, so
 * {@link SvgPatternReader} reads the pieces back), its fold and grain lines, and its strokes with their
 * order numbers; then one line per seam between the middles of its two spans, its pieces, edges and spans
 * in data attributes, so that the reader gets the strokes and seams back too ({@link SvgMarkReader}). The
 * fill shows the side facing the viewer: front or back.
 */
public final class SvgPatternWriter {
    /** Fill of a piece showing its front. */
    public static final String FRONT_FILL = "#f4d6b0";
    /** Fill of a piece showing its back. */
    public static final String BACK_FILL = "#b9c9e6";
    private static final double MARGIN_MM = 10;

    private SvgPatternWriter() {
    }

    /**
     * @param p    the pattern
     * @param file where to write; replaced atomically, never left half-written
     * @throws IOException when the file cannot be written
     */
    public static void write(Pattern p, Path file) throws IOException {
        AtomicFiles.write(file, toSvg(p).getBytes(StandardCharsets.UTF_8));
    }

    /**
     * @param p the pattern
     * @return the SVG document
     */
    public static String toSvg(Pattern p) {
        // layout bounds over all pieces
        double[] b = {Double.MAX_VALUE, Double.MAX_VALUE, -Double.MAX_VALUE, -Double.MAX_VALUE};
        double[] l = new double[2];
        for (Piece piece : p.pieces()) {
            double[] xy = piece.outline().densify(Double.MAX_VALUE, 16);
            for (int i = 0; i < xy.length; i += 2) {
                piece.toLayout(xy[i], xy[i + 1], l);
                b[0] = Math.min(b[0], l[0]);
                b[1] = Math.min(b[1], l[1]);
                b[2] = Math.max(b[2], l[0]);
                b[3] = Math.max(b[3], l[1]);
            }
        }
        if (p.pieces().isEmpty()) b = new double[] {0, 0, 0, 0};
        double w = (b[2] - b[0]) * 1000 + 2 * MARGIN_MM, h = (b[3] - b[1]) * 1000 + 2 * MARGIN_MM;
        Page page = new Page(b[0], b[3]);
        StringBuilder s = new StringBuilder();
        s.append("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        s.append(String.format(Locale.ROOT, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%smm\" height=\"%smm\" viewBox=\"0 0 %s %s\">%n",
                num(w), num(h), num(w), num(h)));
        for (int i = 0; i < p.pieces().size(); i++) {
            Piece piece = p.pieces().get(i);
            s.append(String.format(Locale.ROOT, "<g id=\"piece-%d\" data-name=\"%s\" data-flipped=\"%b\">%n", i, xml(piece.name()), piece.flipped()));
            s.append("  <path id=\"").append(xml(piece.name())).append("\" class=\"outline\" fill=\"")
                    .append(piece.flipped() ? BACK_FILL : FRONT_FILL).append("\" stroke=\"#202020\" stroke-width=\"0.5\" d=\"");
            boolean first = true;
            for (Edge e : piece.outline().edges()) {
                if (first) s.append("M ").append(page.pt(piece, e.x0(), e.y0()));
                first = false;
                if (e.isCubic()) {
                    s.append(" C ").append(page.pt(piece, e.c1x(), e.c1y())).append(' ').append(page.pt(piece, e.c2x(), e.c2y()))
                            .append(' ').append(page.pt(piece, e.x1(), e.y1()));
                } else {
                    s.append(" L ").append(page.pt(piece, e.x1(), e.y1()));
                }
            }
            s.append(" Z\"/>\n");
            piece.fold().ifPresent(f -> line(s, "fold", piece, f, page));
            piece.grain().ifPresent(g -> line(s, "grain", piece, g, page));
            for (Stroke2D k : p.strokes()) {
                if (k.piece() != i) continue;
                s.append("  <path class=\"stroke\" data-order=\"").append(k.order()).append("\" fill=\"none\" stroke=\"#c02020\" stroke-width=\"0.8\" d=\"M");
                for (int j = 0; j < k.pointCount(); j++) s.append(j == 0 ? " " : " L ").append(page.pt(piece, k.x(j), k.y(j)));
                s.append("\"/>\n");
            }
            s.append("</g>\n");
        }
        double[] pa = new double[2], pb = new double[2];
        for (int k = 0; k < p.seams().size(); k++) {
            Seam m = p.seams().get(k);
            Piece a = p.pieces().get(m.pieceA()), c = p.pieces().get(m.pieceB());
            Edge ea = a.outline().edge(m.edgeA()), eb = c.outline().edge(m.edgeB());
            ea.point(ea.parameterAt(0.5 * (m.a0() + m.a1())), pa);
            eb.point(eb.parameterAt(0.5 * (m.b0() + m.b1())), pb);
            s.append(String.format(Locale.ROOT, "<path class=\"seam\" data-seam=\"%d\" data-piece-a=\"%s\" data-edge-a=\"%d\" data-span-a=\"%s %s\" "
                            + "data-piece-b=\"%s\" data-edge-b=\"%d\" data-span-b=\"%s %s\" data-reversed=\"%b\" fill=\"none\" stroke=\"#2060c0\" "
                            + "stroke-width=\"0.3\" stroke-dasharray=\"2,1\" d=\"M %s L %s\"/>%n", k, xml(a.name()), m.edgeA(), m.a0(), m.a1(),
                    xml(c.name()), m.edgeB(), m.b0(), m.b1(), m.reversed(), page.pt(a, pa[0], pa[1]), page.pt(c, pb[0], pb[1])));
        }
        s.append("</svg>\n");
        return s.toString();
    }

    private static void line(StringBuilder s, String cls, Piece piece, Segment2D g, Page page) {
        s.append("  <path class=\"").append(cls).append("\" fill=\"none\" stroke=\"#606060\" stroke-width=\"0.3\" d=\"M ")
                .append(page.pt(piece, g.x0(), g.y0())).append(" L ").append(page.pt(piece, g.x1(), g.y1())).append("\"/>\n");
    }

    /** Piece frame to page millimetres. */
    private static final class Page {
        final double minX, maxY;
        final double[] l = new double[2];

        Page(double minX, double maxY) {
            this.minX = minX;
            this.maxY = maxY;
        }

        String pt(Piece piece, double x, double y) {
            piece.toLayout(x, y, l);
            return num((l[0] - minX) * 1000 + MARGIN_MM) + "," + num((maxY - l[1]) * 1000 + MARGIN_MM);
        }
    }

    private static String num(double v) {
        String t = String.format(Locale.ROOT, "%.4f", v);
        t = t.indexOf('.') >= 0 ? t.replaceAll("0+$", "").replaceAll("\\.$", "") : t;
        return "-0".equals(t) ? "0" : t;
    }

    private static String xml(String t) {
        return t.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }
}
