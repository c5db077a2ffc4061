package dev.kitsuke.reproduce;

import java.util.List;
import java.util.Map;

/**
 * What one figure measured.
 *
 * @param id       file stem, {@code fig8} for Fig. 8 and 9
 * @param title    the figure's subject
 * @param claim    what the paper says the figure shows
 * @param finding  what we measured, in words with the numbers
 * @param asPaper  whether the comparison goes the paper's way (false when not judged)
 * @param judged   whether there was anything to compare: a figure whose claim is its picture is not judged
 *                 when nothing is drawn
 * @param metrics  named figures, in order (numbers, booleans and strings; JSON-ready)
 * @param pictures the pictures written, file names in the output folder (empty without OpenGL)
 */
public record FigureReport(String id, String title, String claim, String finding, boolean asPaper, boolean judged,
                           Map<String, Object> metrics, List<String> pictures) {
    /** A judged figure. */
    public FigureReport(String id, String title, String claim, String finding, boolean asPaper, Map<String, Object> metrics,
                        List<String> pictures) {
        this(id, title, claim, finding, asPaper, true, metrics, pictures);
    }

    /** @return the verdict in the progress lines: {@code as}, {@code NOT} or {@code unjudged} */
    public String verdict() {
        return !judged ? "unjudged" : asPaper ? "as" : "NOT";
    }

    /**
     * @param name a metric's name
     * @return its value as a number
     * @throws IllegalArgumentException when there is no such number
     */
    public double number(String name) {
        if (!(metrics.get(name) instanceof Number n)) throw new IllegalArgumentException(id + " has no number '" + name + "'");
        return n.doubleValue();
    }
}
