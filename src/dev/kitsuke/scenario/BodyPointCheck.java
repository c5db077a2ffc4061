package dev.kitsuke.scenario;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.wrap.StrokeCheck;
import java.util.Locale;

/**
 * Refuses a scenario's body stroke point farther than {@link StrokeCheck#MAX_OFF_BODY} from the body
 * surface, before the wrap, naming it by its JSON index; when the point would lie on the body read in
 * another unit, says that body points are in the body file's units (points in metres on a body in cm).
 */
final class BodyPointCheck {
    private static final LengthUnit[] UNITS = {LengthUnit.M, LengthUnit.DM, LengthUnit.CM, LengthUnit.MM};

    private BodyPointCheck() {
    }

    /**
     * @param body   the body, in metres
     * @param points the stroke's body points in the body file's units (#P*3, packed xyz)
     * @param unit   the body file's unit
     * @param where  the stroke's body field ({@code s.json: strokes[0].body})
     * @throws BadInputException naming the first point off the body ({@code s.json: strokes[0].body[1]})
     */
    static void check(Body body, double[] points, LengthUnit unit, String where) {
        SurfacePoint p = new SurfacePoint();
        for (int i = 0; i < points.length; i += 3) {
            double off = offBody(body, points, i, unit.metres(), p);
            if (off <= StrokeCheck.MAX_OFF_BODY) continue;
            String reason = String.format(Locale.ROOT, "is %.1f cm from the body surface (at most %.0f cm)", off * 100,
                    StrokeCheck.MAX_OFF_BODY * 100);
            for (LengthUnit other : UNITS) {
                if (other == unit || offBody(body, points, i, other.metres(), p) > StrokeCheck.MAX_OFF_BODY) continue;
                reason += "; body points are in the body file's units (" + unit.symbol() + "), and read in "
                        + other.symbol() + " this one would lie on the body";
                break;
            }
            throw new BadInputException(where + "[" + i / 3 + "]", reason);
        }
    }

    /** Distance, metres, from point i/3 of pts scaled by metres per unit to the body surface. */
    private static double offBody(Body body, double[] pts, int i, double scale, SurfacePoint p) {
        float x = (float) (pts[i] * scale), y = (float) (pts[i + 1] * scale), z = (float) (pts[i + 2] * scale);
        body.nearest(x, y, z, p);
        double dx = p.x - x, dy = p.y - y, dz = p.z - z;
        return Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
}
