package dev.kitsuke.scenario;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.wrap.ClothStrokeConverter;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import dev.kitsuke.wrap.Wrapper;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;

/**
 * Runs a scenario's {@link Step.Wrap} as Wrap does in the window with strokes on the dressed garment
 * (PAPER.md Fig. 3): each cloth point goes to the nearest point of the garment's surface, which ties the
 * stroke to the cloth triangle under it; {@link ClothStrokeConverter} turns the cloth strokes into the
 * pattern's strokes, and {@link Wrapper} wraps that pattern again with the body strokes, at the scenario's
 * edge length, growth and refinement.
 */
final class StepRewrapper {
    /** How the wrap names a point of a stroke (from 1) at the start of its reason. */
    private static final java.util.regex.Pattern WRAP_POINT = java.util.regex.Pattern.compile("(body )?point (\\d+) (.*)");
    /** How the converter names a cloth stroke (from 1). */
    private static final java.util.regex.Pattern CLOTH_STROKE = java.util.regex.Pattern.compile("cloth stroke (\\d+)");

    private StepRewrapper() {
    }

    /**
     * Refuses a wrap step's body point farther than the wrap allows from the body surface, before anything
     * runs, with the units hint the scenario's strokes get.
     *
     * @param steps the steps, points in metres
     * @param body  the body
     * @param unit  the body file's unit (the points were read in it)
     * @throws BadInputException naming the point ({@code steps[2].wrap.strokes[0].body[1]}), without the scenario file
     */
    static void checkBodyPoints(List<Step> steps, Body body, LengthUnit unit) {
        for (int i = 0; i < steps.size(); i++) {
            if (!(steps.get(i) instanceof Step.Wrap w)) continue;
            for (int k = 0; k < w.strokes().size(); k++) {
                float[] pts = w.strokes().get(k).body();
                double[] inFile = new double[pts.length];
                for (int j = 0; j < pts.length; j++) inFile[j] = pts[j] / unit.metres();
                BodyPointCheck.check(body, inFile, unit, "steps[" + i + "].wrap.strokes[" + k + "].body");
            }
        }
    }

    /**
     * The request that wraps the garment again: the scenario's, with the pattern's strokes those drawn
     * on the cloth and the step's body strokes.
     *
     * @param step     the step
     * @param scenario the scenario's wrap request (body, bones, edge length, growth, refinement, weights)
     * @param pattern  the pattern the garment was made from
     * @param garment  the garment as it is now
     * @param at       the step's name ({@code steps[2].wrap})
     * @return the request
     * @throws BadInputException naming the stroke or point, without the scenario file
     */
    static WrapRequest request(Step.Wrap step, WrapRequest scenario, Pattern pattern, WrapResult garment, String at) {
        float[] pos = garment.state().pos;
        Body cloth = new Body(new TriMesh(pos.clone(), garment.model().tri));
        SurfacePoint sp = new SurfacePoint();
        List<SurfaceStroke> strokes = new ArrayList<>();
        List<float[]> onBody = new ArrayList<>();
        for (int k = 0; k < step.strokes().size(); k++) {
            float[] pts = step.strokes().get(k).cloth();
            int n = pts.length / 3;
            float[] onCloth = new float[pts.length], bary = new float[2 * n];
            int[] tri = new int[n];
            for (int p = 0; p < n; p++) {
                cloth.nearest(pts[3 * p], pts[3 * p + 1], pts[3 * p + 2], sp);
                if (!(sp.distance <= StepRunner.MAX_OFF_CLOTH)) {
                    throw new BadInputException(at + ".strokes[" + k + "].cloth[" + p + "]", String.format(Locale.ROOT,
                            "is %.1f cm from the garment (at most %.0f cm)", sp.distance * 100, StepRunner.MAX_OFF_CLOTH * 100));
                }
                onCloth[3 * p] = sp.x;
                onCloth[3 * p + 1] = sp.y;
                onCloth[3 * p + 2] = sp.z;
                tri[p] = sp.tri;
                bary[2 * p] = sp.v;
                bary[2 * p + 1] = sp.w;
            }
            strokes.add(SurfaceStroke.onCloth(onCloth, tri, bary, k + 1));
            onBody.add(step.strokes().get(k).body());
        }
        Pattern again;
        try {
            again = ClothStrokeConverter.toPattern(pattern, garment, StrokeSet.of(strokes));
        } catch (BadInputException e) {
            throw named(e, at);
        }
        WrapRequest r = scenario;
        return new WrapRequest(r.body(), r.bones(), again, onBody, r.edgeLength(), r.growth(), r.clearance(), r.params(),
                step.relaxIterations().orElse(r.relaxIterations()), r.refine());
    }

    /**
     * Wraps again.
     *
     * @param request the request ({@link #request})
     * @param threads solver threads, or null for the caller's alone
     * @param at      the step's name ({@code steps[2].wrap})
     * @return the new garment
     * @throws BadInputException when the strokes cannot give a wrap, naming the step's stroke ({@code steps[2].wrap.strokes[0].body})
     */
    static WrapResult wrap(WrapRequest request, SolverThreads threads, String at) {
        try {
            return Wrapper.wrap(request, WrapListener.NONE, threads);
        } catch (BadInputException e) {
            throw named(e, at);
        }
    }

    /** The wrap's or the converter's fault, in the step's terms: its strokes by JSON index, body points too. */
    private static BadInputException named(BadInputException e, String at) {
        String where = e.where(), reason = e.reason();
        Matcher c = CLOTH_STROKE.matcher(where);
        if (c.matches()) return new BadInputException(at + ".strokes[" + (Integer.parseInt(c.group(1)) - 1) + "].cloth", reason);
        where = ScenarioRunner.inFileTerms(where);
        if (!where.startsWith("strokes")) return new BadInputException(at, where + ": " + reason);
        Matcher p = WRAP_POINT.matcher(reason);
        if (where.startsWith("strokes[") && p.matches()) {
            // a body point keeps its JSON index; a pattern point was made from the cloth stroke, which has its own count
            where += p.group(1) != null ? ".body[" + (Integer.parseInt(p.group(2)) - 1) + "]" : ".cloth";
            reason = p.group(3);
        }
        return new BadInputException(at + "." + where, reason);
    }
}
