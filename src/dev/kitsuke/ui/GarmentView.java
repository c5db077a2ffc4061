package dev.kitsuke.ui;

import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.cloth.TriangleStrain;
import dev.kitsuke.ui.view3d.StrainMap;
import dev.kitsuke.ui.view3d.View3DPanel;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Consumer;
import javax.swing.SwingUtilities;

/**
 * How the garment shows in the 3D view: its cloth on the renderer (or the part a running wrap has
 * placed), the strain map with its legend, and the relaxation loop that moves it while Relax is on.
 * Event thread, except where a method says otherwise.
 */
final class GarmentView {
    /** What the cloth's colours show. */
    enum Strain {
        /** Front and back colours. */
        NONE,
        /** Each triangle's largest edge strain. */
        EDGE,
        /** Each triangle's area strain. */
        AREA
    }

    private final View3DPanel view;
    private final RelaxLoop loop;
    private final AtomicBoolean framePending = new AtomicBoolean();
    private volatile Strain strain = Strain.NONE;
    private StrainMap legend;
    private Garment shown;
    /** The growth is drawn at most a fifth of the time: a frame at most every this many frame times. */
    static final int GROWTH_FRAME_SHARE = 5;
    /** The longest a growth frame waits after the one before, nanoseconds. */
    static final long MAX_GROWTH_PAUSE = 1_000_000_000L;
    /** When the next growth frame may be drawn (System.nanoTime). */
    private long nextGrowthFrame;
    /** The threads the garments shown relax on (one per processor, at most {@value SolverThreads#MOST}). */
    private final SolverThreads threads = SolverThreads.ofProcessors();

    /**
     * @param view    the 3D view
     * @param relaxed told of each relaxation run when it stops (one edit of the garment)
     */
    GarmentView(View3DPanel view, RelaxLoop.Recorder relaxed) {
        this.view = view;
        this.loop = new RelaxLoop(relaxed);
    }

    /** @param g the garment to show, or null for none (it relaxes on the view's threads from now) */
    void show(Garment g) {
        shown = g;
        if (g != null) g.relaxOn(threads);
        legend();
        if (view.renderer() != null) {
            if (g == null) {
                view.renderer().clearCloth();
            } else {
                float[] pos = g.positions();
                view.renderer().setCloth(g.tri(), pos);
                colour(g, pos);
            }
        }
        view.requestFrame();
    }

    /**
     * Shows the part of the garment a running wrap has placed, leaving out frames that would come sooner
     * than {@value #GROWTH_FRAME_SHARE} times the last frame's time after the one before: where frames are
     * slow to draw (no GPU), watching the growth must not take the processors the wrap runs on.
     *
     * @param f the growth so far
     */
    void growth(WrapTask.Frame f) {
        if (view.renderer() == null) return;
        long now = System.nanoTime();
        if (now < nextGrowthFrame) return;
        // one slow frame (a pause, the first upload of a mesh) holds the growth back a second at most
        nextGrowthFrame = now + Math.min(GROWTH_FRAME_SHARE * view.lastFrameNanos(), MAX_GROWTH_PAUSE);
        view.renderer().setCloth(f.tri(), f.pos());
        view.requestFrame();
    }

    /** @param s what the colours show from now on */
    void setStrain(Strain s) {
        strain = s;
        legend();
        if (shown != null) colour(shown, shown.positions());
        view.requestFrame();
    }

    /** The strain legend shows while a strain map is on and there is a garment to colour. */
    private void legend() {
        if (legend != null) view.removePainter(legend);
        legend = null;
        if (strain != Strain.NONE && shown != null) {
            legend = new StrainMap(strain == Strain.AREA ? "area strain |A / A\u2080 \u2212 1|" : "edge strain |l / l\u2080 \u2212 1|");
            view.addPainter(legend);
        }
    }

    /** @return whether the strain legend is drawn over the view */
    boolean legendShown() {
        return legend != null;
    }

    /**
     * Relaxes a garment continuously until {@link #stopRelaxing}, showing it as it moves.
     *
     * @param g        the garment (shown)
     * @param moved    run on the event thread after bursts, at most once per frame (cloth strokes follow)
     * @param measured gets the quality figures on the event thread, about twice a second
     * @param changed  run on the event thread once, after the first burst, while the run goes on
     */
    void startRelaxing(Garment g, Runnable moved, Consumer<ClothQuality> measured, Runnable changed) {
        AtomicBoolean first = new AtomicBoolean(true);
        loop.start(g, new RelaxLoop.Sink() {
            @Override
            public void positions(float[] pos) {
                moved(g, pos, moved);
                if (first.getAndSet(false)) {
                    SwingUtilities.invokeLater(() -> {
                        if (loop.running() && shown == g) changed.run();
                    });
                }
            }

            @Override
            public void measured(ClothQuality q) {
                SwingUtilities.invokeLater(() -> {
                    if (shown == g) measured.accept(q);
                });
            }
        });
    }

    /**
     * Shows the garment's new positions (any thread: the relaxation and the drag move it off the event
     * thread) and asks for a frame, at most one pending at a time.
     *
     * @param g     the garment that moved
     * @param pos   #V*3 its positions (copied by the renderer before this returns)
     * @param moved run on the event thread before the frame, when g is still the garment shown
     */
    void moved(Garment g, float[] pos, Runnable moved) {
        if (view.renderer() == null) return;
        view.renderer().setClothPositions(pos);
        colour(g, pos);
        if (framePending.compareAndSet(false, true)) {
            SwingUtilities.invokeLater(() -> {
                framePending.set(false);
                if (shown != g) return;
                moved.run();
                view.requestFrame();
            });
        }
    }

    /**
     * Stops relaxing and waits for the burst under way; the run goes to the recorder.
     *
     * @return whether it was relaxing
     */
    boolean stopRelaxing() {
        boolean was = loop.running();
        loop.stop();
        return was;
    }

    /** @return the threads garments relax on (a wrap's too) */
    SolverThreads threads() {
        return threads;
    }

    /** Stops relaxing and ends the threads (the window closes; a relaxation still running goes on on its own thread). */
    void shutDown() {
        stopRelaxing();
        threads.close();
    }

    /**
     * @param g  a garment edited while it may be relaxing
     * @param at a snapshot of it after the edit
     * @return where its relaxation run so far started (the run goes on from {@code at}), or null when
     *         it is not relaxing
     */
    Garment.Snapshot restartRelaxing(Garment g, Garment.Snapshot at) {
        return loop.restart(g, at);
    }

    /** Colours the cloth by strain when a strain map is on, else by its sides (any thread). */
    private void colour(Garment g, float[] pos) {
        if (view.renderer() == null) return;
        Strain s = strain;
        if (s == Strain.NONE) {
            view.renderer().setClothTriangleColors(null);
            return;
        }
        float[] value = new float[g.model().triangleCount()];
        if (s == Strain.AREA) {
            TriangleStrain.area(g.model(), pos, value);
        } else {
            TriangleStrain.edge(g.model(), pos, value);
        }
        view.renderer().setClothTriangleColors(StrainMap.colors(value, new int[value.length]));
    }
}
