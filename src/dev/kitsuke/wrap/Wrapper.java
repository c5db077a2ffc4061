package dev.kitsuke.wrap;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.CreaseMender;
import dev.kitsuke.cloth.Relaxer;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.pattern.PatternMesher;
import dev.kitsuke.pattern.Stroke2D;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.CancellationException;

/**
 * The Wrap operation (PAPER.md Technique 1 and A1): mesh the pattern, place the triangles under each
 * pattern stroke along its body stroke, grow the rest of the garment from the placed cloth while
 * relaxing it, then relax it under gravity, smooth out the knots left where seams meet, and mend the
 * creases.
 */
public final class Wrapper {
    /** Half-width of the band of triangles placed under a stroke, in edge lengths. */
    public static final double BAND_EDGES = 1.5;
    /** Rest distance the growth front advances between two relaxations, in edge lengths. */
    public static final double RING_EDGES = 3;
    /** Rounds of smoothing the knots left after the relaxation ({@link KnotSmoother}), at most. */
    public static final int KNOT_ROUNDS = 4;
    /** Rings of neighbours smoothed around a knot's strained edges. */
    public static final int KNOT_RINGS = 3;
    /** Smoothing sweeps per knot round. */
    public static final int KNOT_SWEEPS = 50;
    /** Relaxation iterations after each knot round. */
    public static final int KNOT_ITERATIONS = 50;
    /** Refinement rounds at most when a request refines ({@link WrapRequest#refine()}). */
    public static final int REFINE_ROUNDS = 2;
    /** Relaxation iterations after each ring of growth. */
    public static final int RING_ITERATIONS = 4;
    /** Steps in which the seams of the pieces grown apart are closed ({@link SeamSewer}). */
    public static final int SEW_STEPS = 8;
    /** Relaxation iterations after each sewing step. */
    public static final int SEW_ITERATIONS = 4;
    /**
     * Strain bound the finished garment is settled to ({@link Relaxer#settle}): below the quality bar's
     * 10 %, so that what the collision gives back after the last pass stays within it.
     */
    public static final float SETTLE_STRAIN = 0.08f;
    /** Passes of the strain limit at most when settling the finished garment. */
    public static final int SETTLE_PASSES = 100;
    /** Rounds of relaxing and settling again after the first settling. */
    public static final int SETTLE_ROUNDS = 3;
    /** Relaxation iterations in each of those rounds. */
    public static final int SETTLE_RELAX_ITERATIONS = 3;

    private Wrapper() {
    }

    /**
     * Wraps a pattern onto a body. Nothing outside the result is changed, so a cancelled or refused
     * wrap leaves the caller's garment as it was.
     *
     * @param request  what to wrap
     * @param listener progress and cancel
     * @return the dressed garment
     * @throws BadInputException     when the strokes cannot give a sensible wrap (the message says why)
     * @throws CancellationException when the listener cancelled
     */
    public static WrapResult wrap(WrapRequest request, WrapListener listener) {
        return wrap(request, listener, null);
    }

    /**
     * {@link #wrap(WrapRequest, WrapListener)} with the relaxation on solver threads: the same garment,
     * bit for bit, sooner where the threads have processors to run on.
     *
     * @param request  what to wrap
     * @param listener progress and cancel
     * @param threads  the threads to relax on (the caller's among them), or null for the caller's alone
     * @return the dressed garment
     * @throws BadInputException     when the strokes cannot give a sensible wrap (the message says why)
     * @throws CancellationException when the listener cancelled
     */
    public static WrapResult wrap(WrapRequest request, WrapListener listener, SolverThreads threads) {
        long start = System.nanoTime();
        Body body = request.body();
        Pattern pattern = sorted(request.pattern());
        List<BodyStroke> onBody = new ArrayList<>();
        List<float[]> offBody = new ArrayList<>();
        for (int k = 0; k < request.bodyStrokes().size(); k++) {
            float[] raw = request.bodyStrokes().get(k);
            float[] off = new float[raw.length / 3];
            try {
                onBody.add(BodyStroke.onSurface(body, raw, request.edgeLength() / 2, off));
            } catch (IllegalArgumentException e) {
                throw new BadInputException("body stroke " + (k + 1), e.getMessage());
            }
            offBody.add(off);
        }
        StrokeCheck.check(pattern, onBody, offBody);

        PatternMesh mesh = PatternMesher.mesh(pattern, request.edgeLength());
        listener.meshed(mesh);
        ClothModel model = ClothModel.builder().triangles(mesh.tri()).restCorners(counterClockwise(mesh)).vertexCount(mesh.vertexCount()).build();
        ClothState state = new ClothState(model.vertexCount);
        int nv = model.vertexCount, nf = model.triangleCount();
        boolean[] placedVertex = new boolean[nv];
        boolean[] placedTri = new boolean[nf];
        float offset = (float) Math.max(request.params().clothOffset(), request.clearance());
        for (int k = 0; k < onBody.size(); k++) {
            Stroke2D s = pattern.strokes().get(k);
            int placed = StrokePlacer.place(mesh, s, onBody.get(k), body, BAND_EDGES * request.edgeLength(), offset,
                    state.pos, placedVertex, placedTri);
            if (placed == 0 && !anyOf(placedTri, mesh, s.piece())) {
                throw new BadInputException("stroke " + (k + 1), "covers no triangle of piece '"
                        + pattern.pieces().get(s.piece()).name() + "': draw it inside the piece, away from its edge");
            }
        }
        if (!listener.progress("placing", 0.05, state.pos, placedTri)) throw new CancellationException();

        Relaxer relaxer = new Relaxer(model, body, request.bones(), request.params(), threads);
        grow(request, mesh, model, state, relaxer, placedVertex, placedTri, listener, threads);

        // everything placed: relax the whole garment under gravity (refined half way when asked)
        int iterations = request.relaxIterations();
        int before = request.refine() ? iterations / 2 : iterations;
        relax(relaxer, state, 0, before, iterations, listener);
        int[] triPiece = mesh.triPiece();
        float[] cornerUv = mesh.cornerUv();
        if (request.refine()) {
            GarmentRefiner.Refined r = GarmentRefiner.refine(model, state, triPiece, mirroredPieces(mesh), body,
                    request.params().clothOffset(), REFINE_ROUNDS);
            model = r.model();
            state = r.state();
            triPiece = r.triPiece();
            cornerUv = r.cornerUv();
            relaxer = new Relaxer(model, body, request.bones(), request.params(), threads);
            relax(relaxer, state, before, iterations, iterations, listener);
        }
        ClothQuality quality = finish(model, state, body, request, relaxer, listener);
        return new WrapResult(mesh, model, state, quality, (System.nanoTime() - start) / 1_000_000, triPiece, cornerUv);
    }

    /**
     * Smooths the knots (cloth crumpled into itself where seams meet) and mends the creases (folds facing
     * the body, edges through it), relaxing after each round. Smoothing can trade a knot for a fold the
     * mending cannot undo, so where there were knots and the smoothed garment still has defects, the garment
     * mended without smoothing is kept instead when its quality is better. Then, where edges are still strained beyond
     * {@link #SETTLE_STRAIN}, the garment is settled ({@link Relaxer#settle}) and, while the best so far has
     * defects, relaxed a little and settled again, for a few rounds at most; the best of these (fewest flipped,
     * crossing and penetrating parts, then the lowest strain; the latest of equals) is kept unless it is worse
     * than the garment before settling. The listener hears of each step (and may cancel between them).
     *
     * @return the quality of the garment as it is left
     */
    private static ClothQuality finish(ClothModel model, ClothState state, Body body, WrapRequest request, Relaxer relaxer,
                                       WrapListener listener) {
        ClothQuality quality = mend(model, state, body, request, relaxer, listener);
        if (quality.edgeStrainMax() <= SETTLE_STRAIN) return quality;
        finishing(listener, "settling", state);
        ClothState settled = state.copy();
        relaxer.settle(settled, SETTLE_STRAIN, SETTLE_PASSES);
        ClothQuality once = ClothQuality.measure(model, settled.pos, body, request.bones());
        // settling can leave a crumpled knot facing the body: a few relaxation iterations turn such triangles
        // back out, and settling again takes back the strain they bring; each round can also fold one back in,
        // so the best round is kept (the latest of equals), and the rounds stop once it has no defects
        ClothState again = settled.copy();
        for (int round = 0; round < SETTLE_ROUNDS && defects(once) > 0; round++) {
            finishing(listener, "settling", state);
            relaxer.relax(again, SETTLE_RELAX_ITERATIONS);
            relaxer.settle(again, SETTLE_STRAIN, SETTLE_PASSES);
            ClothQuality q = ClothQuality.measure(model, again.pos, body, request.bones());
            if (worse(q, once)) continue;
            settled.copyFrom(again);
            once = q;
        }
        if (worse(once, quality)) return quality;
        state.copyFrom(settled);
        return once;
    }

    /**
     * Smooths the knots and mends the creases ({@link #finish}).
     *
     * @return the quality of the garment as it is left
     */
    private static ClothQuality mend(ClothModel model, ClothState state, Body body, WrapRequest request, Relaxer relaxer,
                                     WrapListener listener) {
        float offset = request.params().clothOffset();
        ClothState plain = KnotSmoother.strainedEdges(model, state.pos) > 0 ? state.copy() : null;
        if (plain != null) {
            finishing(listener, "smoothing knots", state);
            KnotSmoother.smooth(model, state, body, relaxer, offset, KNOT_RINGS, KNOT_ROUNDS, KNOT_SWEEPS, KNOT_ITERATIONS);
        }
        finishing(listener, "mending creases", state);
        CreaseMender.mend(model, state, body, relaxer, offset, CreaseMender.ROUNDS, CreaseMender.ITERATIONS);
        ClothQuality quality = ClothQuality.measure(model, state.pos, body, request.bones());
        // smoothed without defects: the garment mended unsmoothed could only beat it on strain, which settling takes down next
        if (plain == null || defects(quality) == 0) return quality;
        finishing(listener, "mending creases", state);
        CreaseMender.mend(model, plain, body, relaxer, offset, CreaseMender.ROUNDS, CreaseMender.ITERATIONS);
        ClothQuality unsmoothed = ClothQuality.measure(model, plain.pos, body, request.bones());
        if (worse(quality, unsmoothed)) {
            state.copyFrom(plain);
            return unsmoothed;
        }
        return quality;
    }

    /** Tells the listener of a finishing step (the relaxation is done: fraction 1); a cancel there stops the wrap. */
    private static void finishing(WrapListener listener, String phase, ClothState state) {
        if (!listener.progress(phase, 1.0, state.pos, null)) throw new CancellationException();
    }

    /** Whether a has more defects than b, or as many and a larger strain. */
    private static boolean worse(ClothQuality a, ClothQuality b) {
        int da = defects(a), db = defects(b);
        return da != db ? da > db : a.edgeStrainMax() > b.edgeStrainMax();
    }

    /** Flipped triangles, edges through the body or a bone, penetrating and NaN vertices. */
    private static int defects(ClothQuality q) {
        return q.flippedTriangles() + q.crossingEdges() + q.penetratingVertices() + q.nanVertices() + q.boneCrossingEdges();
    }

    /** Relaxation iterations from..to of total, telling the listener every 10. */
    private static void relax(Relaxer relaxer, ClothState state, int from, int to, int total, WrapListener listener) {
        for (int done = from; done < to; ) {
            int step = Math.min(10, to - done);
            relaxer.relax(state, step);
            done += step;
            if (!listener.progress("relaxing", 0.5 + 0.5 * done / total, state.pos, null)) throw new CancellationException();
        }
    }

    /** Per piece, whether the cloth's rest corners mirror the pattern's ({@link #counterClockwise}). */
    private static boolean[] mirroredPieces(PatternMesh mesh) {
        boolean[] m = new boolean[mesh.pieceCount()];
        for (int i = 0; i < m.length; i++) {
            int f = mesh.pieceTriangleStart(i);
            m[i] = f < mesh.pieceTriangleStart(i + 1) && mesh.restSignedArea(f) < 0;
        }
        return m;
    }

    /**
     * Grows the garment in two phases: first every stroked piece on its own from its strokes (the
     * seams cut open), then, with the seams sewn in steps and welded, the pieces without strokes out
     * through their seams.
     */
    private static void grow(WrapRequest request, PatternMesh mesh, ClothModel model, ClothState state, Relaxer relaxer,
                             boolean[] placedVertex, boolean[] placedTri, WrapListener listener, SolverThreads threads) {
        int nv = model.vertexCount, nf = model.triangleCount();
        SeamSplit split = SeamSplit.of(model.tri, model.restUv, mesh.triPiece());
        int nc = split.copyCount();
        ClothModel splitModel = ClothModel.builder().triangles(split.tri).restCorners(model.restUv).vertexCount(nc).build();
        ClothState splitState = new ClothState(nc);
        boolean[] placedCopy = new boolean[nc];
        for (int c = 0; c < 3 * nf; c++) {
            if (!placedTri[c / 3]) continue;
            int copy = split.tri[c], v = model.tri[c];
            System.arraycopy(state.pos, 3 * v, splitState.pos, 3 * copy, 3);
            placedCopy[copy] = true;
        }
        Relaxer splitRelaxer = new Relaxer(splitModel, request.body(), request.bones(), request.params(), threads);
        growPhase(request, splitModel, splitState, splitRelaxer, placedCopy, placedTri, listener, 0.05, 0.3, split.vertexOf, nv);
        // close the seams gradually, so a gap or overlap between pieces spreads over them
        float offset = (float) Math.max(request.params().clothOffset(), request.clearance());
        SeamSewer.sew(split, splitState, placedCopy, placedTri, splitRelaxer, request.body(), offset, SEW_STEPS, SEW_ITERATIONS);

        // weld: each welded vertex at the (now common) place of its copies
        int[] count = new int[nv];
        Arrays.fill(state.pos, 0);
        for (int c = 0; c < nc; c++) {
            if (!placedCopy[c]) continue;
            int v = split.vertexOf[c];
            for (int k = 0; k < 3; k++) state.pos[3 * v + k] += splitState.pos[3 * c + k];
            count[v]++;
        }
        for (int v = 0; v < nv; v++) {
            placedVertex[v] = count[v] > 0;
            for (int k = 0; k < 3 && count[v] > 1; k++) state.pos[3 * v + k] /= count[v];
        }
        growPhase(request, model, state, relaxer, placedVertex, placedTri, listener, 0.35, 0.15, null, nv);
        for (int v = 0; v < nv; v++) {
            if (!placedVertex[v]) {
                throw new BadInputException("pattern", "part of the garment is joined to no stroked piece by a seam: sew it or draw a stroke on it");
            }
        }
    }

    /**
     * One phase of growth; vertices not yet placed are held still while the placed part relaxes.
     *
     * @param vertexOf #C the welded vertex of each of the state's vertices when it grows the split cloth
     *                 (the listener is shown the welded garment), or null when the state is the welded cloth
     * @param nv       the welded garment's vertex count
     */
    private static void growPhase(WrapRequest request, ClothModel model, ClothState state, Relaxer relaxer, boolean[] placedVertex,
                                  boolean[] placedTri, WrapListener listener, double from, double span, int[] vertexOf, int nv) {
        Body body = request.body();
        float offset = (float) Math.max(request.params().clothOffset(), request.clearance());
        int nc = model.vertexCount, nf = model.triangleCount();
        float[] shown = vertexOf == null ? state.pos : new float[3 * nv];
        SurfacePoint sp = new SurfacePoint();
        ClothGrower.Projector projector = (pos, v, onto) -> {
            body.nearest(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2], sp);
            // seed the tracker here, so its next walk starts next to the vertex
            state.bodyTri[v] = sp.tri;
            if (onto || !sp.outside(pos[3 * v], pos[3 * v + 1], pos[3 * v + 2]) || sp.distance < offset) {
                pos[3 * v] = sp.x + offset * sp.nx;
                pos[3 * v + 1] = sp.y + offset * sp.ny;
                pos[3 * v + 2] = sp.z + offset * sp.nz;
            }
        };
        ClothGrower.RingListener ring = (ptri, pvert, placed) -> {
            for (int v = 0; v < nc; v++) state.pinned[v] = !pvert[v];
            relaxer.setActive(ptri, pvert);
            relaxer.relax(state, RING_ITERATIONS);
            if (vertexOf != null) {
                // a welded vertex is shown where one of its placed copies is
                for (int c = 0; c < nc; c++) {
                    if (pvert[c]) System.arraycopy(state.pos, 3 * c, shown, 3 * vertexOf[c], 3);
                }
            }
            return listener.progress("growing", from + span * placed / nf, shown, ptri);
        };
        int placed = ClothGrower.grow(model.tri, model.restUv, model.topology, state.pos, placedVertex, placedTri,
                request.growth(), RING_EDGES * request.edgeLength(), projector, ring);
        Arrays.fill(state.pinned, false);
        relaxer.setActive(null, null);
        if (placed < 0) throw new CancellationException();
    }

    private static boolean anyOf(boolean[] placedTri, PatternMesh mesh, int piece) {
        for (int f = mesh.pieceTriangleStart(piece); f < mesh.pieceTriangleStart(piece + 1); f++) {
            if (placedTri[f]) return true;
        }
        return false;
    }

    /**
     * The rest corners with every flipped piece's triangles mirrored (u to -u). The mesher winds each
     * triangle counter-clockwise seen from the piece's front, which for a flipped piece is clockwise in
     * its own frame; the cloth wants its rest triangles counter-clockwise, and a mirror image has the
     * same lengths and angles.
     */
    private static float[] counterClockwise(PatternMesh mesh) {
        float[] uv = mesh.cornerUv().clone();
        for (int f = 0; f < mesh.triangleCount(); f++) {
            if (mesh.restSignedArea(f) >= 0) continue;
            for (int k = 0; k < 3; k++) uv[6 * f + 2 * k] = -uv[6 * f + 2 * k];
        }
        return uv;
    }

    /** The pattern with its strokes in order of their numbers (pair k is the k-th). */
    private static Pattern sorted(Pattern p) {
        List<Stroke2D> s = new ArrayList<>(p.strokes());
        s.sort(Comparator.comparingInt(Stroke2D::order));
        return p.withStrokes(s);
    }
}
