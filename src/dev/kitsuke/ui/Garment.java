package dev.kitsuke.ui;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.ClothModel;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.cloth.Relaxer;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.wrap.WrapResult;
import java.util.Arrays;

/**
 * The garment on the body in the window: what a wrap made, the pattern it was made from, and its
 * state as relaxation moves it. The relaxation thread and the event thread share it: every access
 * to the state goes through this object's lock, and readers get copies. A {@link Snapshot} copies what
 * edits change (positions, pins), for undo.
 */
final class Garment {
    private final WrapResult result;
    private final Pattern pattern;
    private final Body body;
    private final BoneSet bones;
    private final ClothState state;
    private final RelaxParams params;
    /** The threads its relaxers run on, or null for the caller's alone ({@link #relaxOn}). */
    private SolverThreads threads;
    /** The relaxer of {@link #edit}, made on first use. */
    private Relaxer relaxer;
    /** The relaxer of {@link #relax}: the same weights with slack gravity (hanging cloth carried), made on first use. */
    private Relaxer resting;
    private ClothQuality quality;

    /**
     * @param result  what the wrap made (its state is copied, so the result stays as it was)
     * @param pattern the pattern it was wrapped from, with the strokes used
     * @param body    the body
     * @param bones   its bones
     * @param params  the relaxation weights
     */
    Garment(WrapResult result, Pattern pattern, Body body, BoneSet bones, RelaxParams params) {
        this.result = result;
        this.pattern = pattern;
        this.body = body;
        this.bones = bones;
        this.state = result.state().copy();
        this.params = params;
        this.quality = result.quality();
    }

    /** @return the wrap this garment came from */
    WrapResult result() {
        return result;
    }

    /** @return the pattern it was wrapped from */
    Pattern pattern() {
        return pattern;
    }

    /** @return its meshed pattern (rest coordinates and pieces of its triangles) */
    PatternMesh mesh() {
        return result.mesh();
    }

    /** @return the cloth */
    ClothModel model() {
        return result.model();
    }

    /** @return #F*3 its triangles */
    int[] tri() {
        return result.model().tri;
    }

    /** @return a copy of its positions now, #V*3 */
    synchronized float[] positions() {
        return state.pos.clone();
    }

    /**
     * Relaxes it as Relax in the window does ({@link RelaxParams#slackGravity}: a garment left relaxing
     * settles instead of creeping down the body).
     *
     * @param iterations how many
     * @param dest       #V*3, receives the positions after
     * @return dest
     */
    synchronized float[] relax(int iterations, float[] dest) {
        // relaxed on and on, the garment rests: taut cloth carries its weight instead of creeping down
        if (resting == null) resting = new Relaxer(result.model(), body, bones, params.withSlackGravity(true), threads);
        resting.relax(state, iterations);
        System.arraycopy(state.pos, 0, dest, 0, dest.length);
        return dest;
    }

    /**
     * Lets its relaxation run on solver threads (the same result, sooner), from the next relaxer it makes:
     * the window's, given when the garment is shown. A relaxer already made keeps its threads.
     *
     * @param threads the threads, or null for the caller's alone
     */
    synchronized void relaxOn(SolverThreads threads) {
        this.threads = threads;
    }

    /** @return the body it is on */
    Body body() {
        return body;
    }

    /**
     * Edits the state under the lock (a drag event, a pin click), the only way besides {@link #relax}
     * that changes it, so one thread owns it at a time.
     *
     * @param edit what to do, given the state and the garment's relaxer (valid only during the call)
     * @param dest #V*3, receives the positions after, or null
     * @return dest
     */
    synchronized float[] edit(java.util.function.BiConsumer<ClothState, Relaxer> edit, float[] dest) {
        if (relaxer == null) relaxer = new Relaxer(result.model(), body, bones, params, threads);
        edit.accept(state, relaxer);
        if (dest != null) System.arraycopy(state.pos, 0, dest, 0, dest.length);
        return dest;
    }

    /** @return a copy of its pins now, #V */
    synchronized boolean[] pins() {
        return state.pinned.clone();
    }

    /**
     * Measures its quality now (exact checks; tens of milliseconds) and keeps the figures.
     *
     * @return the figures
     */
    ClothQuality measure() {
        float[] pos = positions();
        ClothQuality q = ClothQuality.measure(model(), pos, body, bones);
        synchronized (this) {
            quality = q;
        }
        return q;
    }

    /** @return the figures measured last */
    synchronized ClothQuality quality() {
        return quality;
    }

    /**
     * What an edit of the garment changes, copied: positions, pins, contacts and the figures. Not the
     * tracked body points, which the relaxation finds again (they follow from the positions). About 14
     * bytes a vertex.
     *
     * @param model   the cloth these arrays index
     * @param pos     #V*3 positions
     * @param pinned  #V pins
     * @param contact #V contacts with the body at the last collision step
     * @param quality the figures measured last
     */
    record Snapshot(ClothModel model, float[] pos, boolean[] pinned, boolean[] contact, ClothQuality quality) {
        /**
         * @param o another snapshot
         * @return whether both hold the same cloth, bit for bit (the figures aside)
         */
        boolean sameCloth(Snapshot o) {
            return o.model == model && Arrays.equals(o.pos, pos) && Arrays.equals(o.pinned, pinned) && Arrays.equals(o.contact, contact);
        }

        /** @return the bytes its arrays take */
        long bytes() {
            return 4L * pos.length + pinned.length + contact.length;
        }
    }

    /** @return a copy of what edits change, as it is now */
    synchronized Snapshot snapshot() {
        return new Snapshot(model(), state.pos.clone(), state.pinned.clone(), state.contact.clone(), quality);
    }

    /**
     * Puts the garment back as a snapshot of it was (undo, redo). The tracked body points are found
     * again at the next relaxation step.
     *
     * @param s a snapshot of this garment
     * @throws IllegalArgumentException when it is of another cloth
     */
    synchronized void restore(Snapshot s) {
        if (s.model() != model()) throw new IllegalArgumentException("snapshot of another cloth");
        System.arraycopy(s.pos(), 0, state.pos, 0, state.pos.length);
        System.arraycopy(s.pinned(), 0, state.pinned, 0, state.pinned.length);
        System.arraycopy(s.contact(), 0, state.contact, 0, state.contact.length);
        state.setTracked(false);
        quality = s.quality();
    }
}
