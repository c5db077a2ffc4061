package dev.kitsuke.reproduce;

import java.util.List;
import java.util.Locale;

/** The gallery's {@code index.html}: for each figure, the paper's claim beside our pictures and numbers. */
final class IndexPage {
    private IndexPage() {
    }

    /**
     * @param reports     the figures run, in order
     * @param settings    the settings they ran with
     * @param totalMillis how long the whole run took
     * @return the page
     */
    static String html(List<FigureReport> reports, ReproduceSettings settings, long totalMillis) {
        StringBuilder b = new StringBuilder();
        b.append("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>Kitsuke: the paper's figures reproduced</title>\n")
                .append("<style>body{font-family:sans-serif;max-width:1200px;margin:2em auto;color:#222}")
                .append("table{border-collapse:collapse;width:100%}td{vertical-align:top;border-top:1px solid #ccc;padding:.6em}")
                .append("td.claim{width:28%}img{max-width:100%}.yes{color:#17702a}.no{color:#a3300f}code{font-size:90%}</style></head><body>\n")
                .append("<h1>Igarashi &amp; Hughes, \"Clothing Manipulation\": the figures reproduced</h1>\n")
                .append(String.format(Locale.ROOT, "<p>Default body and garments, %.1f cm cloth edges (%.1f cm for Fig. 13, 14), %d relaxation "
                        + "iterations after each wrap, %d mouse events per drag; the whole run took %.1f s. Each figure's numbers are in "
                        + "<code>figN.json</code>.</p>\n", 100 * settings.edgeLength(), 100 * settings.coarseEdgeLength(),
                        settings.relaxIterations(), settings.dragMoves(), totalMillis / 1000.0))
                .append("<table>\n");
        for (FigureReport r : reports) {
            b.append("<tr><td class=\"claim\"><h3 id=\"").append(r.id()).append("\">").append(escape(label(r))).append("</h3>")
                    .append("<p><b>").append(escape(r.title())).append("</b></p><p>Paper: ").append(escape(r.claim())).append("</p></td>\n<td>");
            for (String p : r.pictures()) b.append("<img src=\"").append(escape(p)).append("\" alt=\"").append(escape(r.title())).append("\"><br>");
            b.append("<p class=\"").append(r.asPaper() ? "yes" : "no").append("\"><b>")
                    .append(!r.judged() ? "Not judged: nothing drawn." : r.asPaper() ? "As the paper says." : "Not (all) the paper's way.")
                    .append("</b></p>")
                    .append("<p>Ours: ").append(escape(r.finding())).append("</p>")
                    .append("<p><a href=\"").append(r.id()).append(".json\">").append(r.id()).append(".json</a></p></td></tr>\n");
        }
        return b.append("</table></body></html>\n").toString();
    }

    /** "Fig. 8, 9" from the report's id and title numbers. */
    private static String label(FigureReport r) {
        Figure f = Figures.covering(Integer.parseInt(r.id().substring(3)));
        if (f == null) return r.id();
        StringBuilder s = new StringBuilder("Fig. ");
        for (int i = 0; i < f.numbers().length; i++) s.append(i > 0 ? ", " : "").append(f.numbers()[i]);
        return s.toString();
    }

    static String escape(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }
}
