package dev.kitsuke.pattern.io;

import dev.kitsuke.io.BadInputException;
import org.apache.batik.parser.ParseException;
import org.apache.batik.parser.TransformListHandler;
import org.apache.batik.parser.TransformListParser;
import org.joml.Matrix3x2d;

/**
 * Parses an SVG {@code transform} attribute with Batik's {@code TransformListParser} into a JOML affine
 * matrix. A list {@code "A B"} is the product A B: B applies first, as in SVG.
 */
final class SvgTransforms {
    private SvgTransforms() {
    }

    /**
     * @param text  the attribute value (null or blank: identity)
     * @param where the element, for messages
     * @param dest  receives the matrix
     * @return dest
     * @throws BadInputException when the list does not parse
     */
    static Matrix3x2d parse(String text, String where, Matrix3x2d dest) {
        dest.identity();
        if (text == null || text.isBlank()) return dest;
        TransformListParser p = new TransformListParser();
        p.setTransformListHandler(new TransformListHandler() {
            @Override public void startTransformList() { }
            @Override public void endTransformList() { }

            @Override
            public void matrix(float a, float b, float c, float d, float e, float f) {
                dest.mul(new Matrix3x2d(a, b, c, d, e, f));
            }

            @Override public void rotate(float theta) { dest.rotate(Math.toRadians(theta)); }

            @Override
            public void rotate(float theta, float cx, float cy) {
                dest.translate(cx, cy).rotate(Math.toRadians(theta)).translate(-cx, -cy);
            }

            @Override public void translate(float tx) { dest.translate(tx, 0); }
            @Override public void translate(float tx, float ty) { dest.translate(tx, ty); }
            @Override public void scale(float s) { dest.scale(s, s); }
            @Override public void scale(float sx, float sy) { dest.scale(sx, sy); }
            @Override public void skewX(float a) { dest.mul(new Matrix3x2d(1, 0, Math.tan(Math.toRadians(a)), 1, 0, 0)); }
            @Override public void skewY(float a) { dest.mul(new Matrix3x2d(1, Math.tan(Math.toRadians(a)), 0, 1, 0, 0)); }
        });
        try {
            p.parse(text);
        } catch (ParseException e) {
            throw new BadInputException(where, "bad transform \"" + abbreviate(text) + "\"");
        }
        return dest;
    }

    static String abbreviate(String s) {
        String t = s.strip().replaceAll("\\s+", " ");
        return t.length() > 40 ? t.substring(0, 40) + "..." : t;
    }
}
