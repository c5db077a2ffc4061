package dev.kitsuke.scenario;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.cloth.Relaxer;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.drag.DragStroke;
import dev.kitsuke.drag.Dragger;
import dev.kitsuke.drag.PinMode;
import dev.kitsuke.drag.Pins;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.wrap.UnstrokedPieceCheck;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Runs a scenario's {@link Step}s in order on a dressed garment (PAPER.md Technique 2 headless): pins,
 * unpins, drags ({@link DragStroke} with the paper's attenuated pins and
 * {@link Dragger#DEFAULT_RELAX_ITERATIONS} between events), relaxations and wraps again with strokes on
 * the cloth (Fig. 3), measuring the cloth after each step.
 */
public final class StepRunner {
    /** Farthest a step's point may lie from the cloth vertex (or pin) it names, metres. */
    public static final double MAX_OFF_CLOTH = 0.05;

    private StepRunner() {
    }

    /**
     * Runs the {@code "steps"} of a scenario file on its dressed garment: points are read in the body
     * file's units, as the strokes are.
     *
     * @param inputs the scenario's inputs ({@link ScenarioRunner#load})
     * @param result its wrap ({@link ScenarioRunner#wrap}); its state is changed in place
     * @return the garment after the steps, with one result per step (none when the scenario has no steps)
     */
    public static Dressed run(ScenarioInputs inputs, WrapResult result) {
        return run(inputs, result, null);
    }

    /**
     * {@link #run(ScenarioInputs, WrapResult)} relaxing on solver threads (the same result, bit for bit).
     *
     * @param inputs  the scenario's inputs ({@link ScenarioRunner#load})
     * @param result  its wrap; its state is changed in place
     * @param threads the threads, or null for the caller's alone
     * @return the garment after the steps, with one result per step
     */
    public static Dressed run(ScenarioInputs inputs, WrapResult result, SolverThreads threads) {
        try {
            return run(inputs.steps(), inputs.request(), result, threads);
        } catch (BadInputException e) {
            throw new BadInputException(inputs.scenario().file() + ": " + e.where(), e.reason());
        }
    }

    /**
     * Vertex v if it lies within {@link #MAX_OFF_CLOTH} of point k of pts, for a step's point: a point
     * far from the cloth is a mistake in the scenario, not a wish to grab the nearest thing.
     */
    private static int near(float[] pos, int v, float[] pts, int k, String where, String what) {
        double d = v < 0 ? Double.POSITIVE_INFINITY
                : Math.sqrt(sq(pos[3 * v] - pts[k]) + sq(pos[3 * v + 1] - pts[k + 1]) + sq(pos[3 * v + 2] - pts[k + 2]));
        if (!(d <= MAX_OFF_CLOTH)) {
            throw new BadInputException(where, String.format(Locale.ROOT, "no %s within %.0f cm of the point (nearest %s)",
                    what, MAX_OFF_CLOTH * 100, v < 0 ? "none" : String.format(Locale.ROOT, "%.1f cm", d * 100)));
        }
        return v;
    }

    /**
     * Refuses a drag whose target lies more than {@link #MAX_OFF_CLOTH} from the body surface: the drag
     * takes its target to the surface, so a far one is a mistake (wrong units, a typo), not a wish.
     *
     * @param steps the steps, points in metres
     * @param body  the body they are for
     * @throws BadInputException naming the step ({@code steps[2].drag.to}), without the scenario file
     */
    public static void checkTargets(List<Step> steps, Body body) {
        SurfacePoint p = new SurfacePoint();
        for (int i = 0; i < steps.size(); i++) {
            if (!(steps.get(i) instanceof Step.Drag d)) continue;
            float[] to = d.to();
            body.nearest(to[0], to[1], to[2], p);
            double off = Math.sqrt(sq(p.x - to[0]) + sq(p.y - to[1]) + sq(p.z - to[2]));
            if (off > MAX_OFF_CLOTH) {
                throw new BadInputException("steps[" + i + "].drag.to", String.format(Locale.ROOT,
                        "is %s from the body surface (at most %.0f cm: a drag takes its target to the surface)",
                        off < 1 ? String.format(Locale.ROOT, "%.1f cm", off * 100) : String.format(Locale.ROOT, "%.2f m", off),
                        MAX_OFF_CLOTH * 100));
            }
        }
    }

    private static boolean anyPinned(boolean[] pinned) {
        for (boolean p : pinned) {
            if (p) return true;
        }
        return false;
    }

    private static double sq(double x) {
        return x * x;
    }


    /**
     * Runs steps on a dressed garment.
     *
     * @param steps   the steps, points in metres
     * @param request the wrap's request: body, bones and relaxation weights for every step, and what a
     *                {@link Step.Wrap} wraps again with (its pattern, edge length, growth, refinement)
     * @param result  the garment; its state is changed in place
     * @param threads the threads, or null for the caller's alone
     * @return the garment after the steps, with one result per step
     * @throws BadInputException naming the step ({@code steps[2].drag.from}), without the scenario file
     */
    public static Dressed run(List<Step> steps, WrapRequest request, WrapResult result, SolverThreads threads) {
        Body body = request.body();
        BoneSet bones = request.bones();
        RelaxParams params = request.params();
        WrapResult garment = result;
        Pattern pattern = request.pattern();
        ClothModel model = garment.model();
        ClothState state = garment.state();
        Relaxer relaxer = new Relaxer(model, body, bones, params, threads);
        Dragger dragger = new Dragger(model, relaxer);
        Relaxer resting = null;
        List<StepResult> out = new ArrayList<>();
        List<String> warnings = new ArrayList<>();
        float[] before = new float[state.pos.length];
        boolean[] wasPinned = new boolean[state.vertexCount()];
        for (int i = 0; i < steps.size(); i++) {
            Step step = steps.get(i);
            before = copy(state.pos, before);
            wasPinned = copy(state.pinned, wasPinned);
            String at = "steps[" + i + "]";
            if (step instanceof Step.Pin p) {
                for (int k = 0; k < p.points().length; k += 3) {
                    near(state.pos, Pins.nearestVertex(state.pos, p.points()[k], p.points()[k + 1], p.points()[k + 2]), p.points(), k,
                            at + ".pin[" + k / 3 + "]", "cloth vertex");
                    Pins.pin(state, p.points()[k], p.points()[k + 1], p.points()[k + 2]);
                }
            } else if (step instanceof Step.Unpin u) {
                for (int k = 0; k < u.points().length; k += 3) {
                    if (!anyPinned(state.pinned)) throw new BadInputException(at + ".unpin[" + k / 3 + "]", "there are no pins to unpin");
                    int v = Pins.unpin(state, u.points()[k], u.points()[k + 1], u.points()[k + 2]);
                    near(state.pos, v, u.points(), k, at + ".unpin[" + k / 3 + "]", "pin");
                }
            } else if (step instanceof Step.Drag d) {
                int v = near(state.pos, Pins.nearestVertex(state.pos, d.from()[0], d.from()[1], d.from()[2]), d.from(), 0,
                        at + ".drag.from", "cloth vertex");
                // a pinned vertex never moves: the drag would pull the cloth around a point that stays put
                if (state.pinned[v]) throw new BadInputException(at + ".drag.from", "the cloth vertex there is pinned and does not move; unpin it first");
                DragStroke.perform(dragger, state, body, v, d.to(), d.mode(), PinMode.ATTENUATED, d.moves());
            } else if (step instanceof Step.Relax r) {
                // a relax step lets the garment rest as Relax in the window does: slack gravity, hanging cloth carried
                if (resting == null) resting = new Relaxer(model, body, bones, params.withSlackGravity(true), threads);
                resting.relax(state, r.iterations());
            } else if (step instanceof Step.Wrap w) {
                WrapRequest again = StepRewrapper.request(w, request, pattern, garment, at + ".wrap");
                WrapResult next = StepRewrapper.wrap(again, threads, at + ".wrap");
                String twisted = UnstrokedPieceCheck.hint(again.pattern(), next);
                if (twisted != null) warnings.add(at + ".wrap: " + twisted);
                // a new garment: no pins (as in the window), and solvers of its own
                out.add(measure(i, step, garment.mesh().vertexCount(), next.model(), next.state(), before, wasPinned, body, bones));
                garment = next;
                pattern = again.pattern();
                model = garment.model();
                state = garment.state();
                relaxer = new Relaxer(model, body, bones, params, threads);
                dragger = new Dragger(model, relaxer);
                resting = null;
                continue;
            }
            out.add(measure(i, step, state.vertexCount(), model, state, before, wasPinned, body, bones));
        }
        return new Dressed(result.quality(), result.millis(), garment, pattern, out, warnings);
    }

    /** src into dest, or into a new array when dest is not src's size (after a wrap step). */
    private static float[] copy(float[] src, float[] dest) {
        float[] d = dest.length == src.length ? dest : new float[src.length];
        System.arraycopy(src, 0, d, 0, src.length);
        return d;
    }

    private static boolean[] copy(boolean[] src, boolean[] dest) {
        boolean[] d = dest.length == src.length ? dest : new boolean[src.length];
        System.arraycopy(src, 0, d, 0, src.length);
        return d;
    }

    /**
     * The cloth's figures after a step; displacements over its first n vertices (all of them, or for a
     * wrap step the pattern mesh's, which the old and the new garment share: refinement appends its vertices).
     */
    private static StepResult measure(int i, Step step, int n, ClothModel model, ClothState s, float[] before, boolean[] wasPinned,
                                      Body body, BoneSet bones) {
        double sum = 0, max = 0, pinnedMoved = 0;
        n = Math.min(n, Math.min(s.vertexCount(), before.length / 3));
        for (int v = 0; v < n; v++) {
            double dx = s.pos[3 * v] - before[3 * v], dy = s.pos[3 * v + 1] - before[3 * v + 1], dz = s.pos[3 * v + 2] - before[3 * v + 2];
            double d = Math.sqrt(dx * dx + dy * dy + dz * dz);
            sum += d;
            max = Math.max(max, d);
            if (wasPinned[v] && s.pinned[v]) pinnedMoved = Math.max(pinnedMoved, d);
        }
        return new StepResult(i, step.kind(), ClothQuality.measure(model, s.pos, body, bones), n > 0 ? sum / n : 0, max,
                Pins.count(s.pinned), pinnedMoved);
    }
}
