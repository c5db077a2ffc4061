package dev.kitsuke.pattern.io;

import dev.kitsuke.io.BadInputException;
import org.apache.batik.parser.LengthHandler;
import org.apache.batik.parser.LengthParser;
import org.apache.batik.parser.ParseException;

/** SVG lengths (Batik's {@code LengthParser}) in metres: mm, cm, in, pt, pc, and px or no unit at 96 dpi. */
final class SvgUnits {
    /** One CSS pixel in metres. */
    static final double PX = 0.0254 / 96;

    private SvgUnits() {
    }

    /**
     * @param text  a length such as {@code "210mm"}; null, blank or a percentage give NaN
     * @param where the attribute, for messages
     * @return the length in metres, or NaN when it has no absolute size
     * @throws BadInputException when it does not parse or uses em/ex
     */
    static double metres(String text, String where) {
        if (text == null || text.isBlank()) return Double.NaN;
        double[] out = {Double.NaN, PX};
        boolean[] relative = {false, false};
        LengthParser p = new LengthParser();
        p.setLengthHandler(new LengthHandler() {
            @Override public void startLength() { }
            @Override public void lengthValue(float v) { out[0] = v; }
            @Override public void em() { relative[1] = true; }
            @Override public void ex() { relative[1] = true; }
            @Override public void in() { out[1] = 0.0254; }
            @Override public void cm() { out[1] = 0.01; }
            @Override public void mm() { out[1] = 0.001; }
            @Override public void pc() { out[1] = 0.0254 / 6; }
            @Override public void pt() { out[1] = 0.0254 / 72; }
            @Override public void px() { out[1] = PX; }
            @Override public void percentage() { relative[0] = true; }
            @Override public void endLength() { }
        });
        try {
            p.parse(text.strip());
        } catch (ParseException e) {
            throw new BadInputException(where, "bad length \"" + SvgTransforms.abbreviate(text) + "\"");
        }
        if (relative[1]) throw new BadInputException(where, "font-relative length \"" + text.strip() + "\" has no absolute size");
        if (relative[0]) return Double.NaN;
        if (!(out[0] > 0) || !Double.isFinite(out[0])) throw new BadInputException(where, "length must be positive, got \"" + text.strip() + "\"");
        return out[0] * out[1];
    }
}
