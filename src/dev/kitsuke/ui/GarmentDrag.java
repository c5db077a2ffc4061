package dev.kitsuke.ui;

import dev.kitsuke.drag.DragMode;
import dev.kitsuke.drag.Dragger;
import dev.kitsuke.drag.PinMode;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;

/**
 * Runs a drag of the garment off the event thread (PAPER.md A2): one worker thread takes the grab, the
 * mouse moves and the release in order, each step under the garment's lock ({@link Garment#edit}). Mouse
 * moves only leave the latest target, and the worker moves the grabbed vertex toward it by at most
 * {@link #MAX_STEP} per drag event (propagation plus {@link Dragger#DEFAULT_RELAX_ITERATIONS} of
 * relaxation), so a fast mouse makes more events, not bigger ones, and the garment catches up with the
 * cursor when the mouse stops.
 */
final class GarmentDrag {
    /** Longest move of the grabbed vertex in one drag event, metres (as the scenario's 10 cm in 20 moves). */
    static final float MAX_STEP = 0.005f;
    /** Events the release may still run to reach the last target (a 50 cm lag at most). */
    static final int CATCH_UP = 100;

    /** Hears the worker. */
    interface Sink {
        /**
         * @param g   the garment moved
         * @param pos #V*3 its positions after an event (the worker's buffer: copy it before returning)
         */
        void moved(Garment g, float[] pos);
    }

    private final Sink sink;
    private final ExecutorService worker = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "kitsuke-drag");
        t.setDaemon(true);
        return t;
    });
    private final AtomicReference<float[]> target = new AtomicReference<>();
    private final AtomicBoolean stepQueued = new AtomicBoolean();
    /** Worker thread only from here on. */
    private Garment garment;
    private Dragger dragger;
    private float[] pos = new float[0];

    /** @param sink told of the positions after each event (worker thread) */
    GarmentDrag(Sink sink) {
        this.sink = sink;
    }

    /**
     * Mouse-down: builds the dependency tree on the garment as it is when the worker gets to it.
     *
     * @param g      the garment
     * @param vertex the grabbed vertex
     * @param mode   how the drag moves the cloth
     * @param pins   how pins act
     */
    void grab(Garment g, int vertex, DragMode mode, PinMode pins) {
        target.set(null);
        worker.execute(() -> {
            if (garment != g) {
                garment = g;
                dragger = null;
                pos = new float[g.model().vertexCount * 3];
            }
            g.edit((s, relaxer) -> {
                if (dragger == null) dragger = new Dragger(g.model(), relaxer);
                dragger.grab(s, vertex, mode, pins);
            }, null);
        });
    }

    /**
     * A mouse move: the grabbed vertex's new target (replaces one not reached yet).
     *
     * @param x target, metres
     * @param y target
     * @param z target
     */
    void moveTo(float x, float y, float z) {
        target.set(new float[] {x, y, z});
        if (stepQueued.compareAndSet(false, true)) worker.execute(this::step);
    }

    /**
     * Mouse-up: the worker reaches the last target, releases (the cloth settles and its creases are mended,
     * {@link Dragger#SETTLE_ITERATIONS}) and then runs {@code done}.
     *
     * @param done run on the worker thread after the release
     */
    void release(Runnable done) {
        worker.execute(() -> {
            float[] t = target.getAndSet(null);
            if (dragger != null && dragger.dragging()) {
                for (int i = 0; t != null && i < CATCH_UP && !advance(t); i++) {
                    sink.moved(garment, pos);
                }
                garment.edit((s, relaxer) -> dragger.release(s), pos);
                sink.moved(garment, pos);
            }
            done.run();
        });
    }

    /** Drops the drag under way and waits for the event being run (another garment is shown). */
    void cancel() {
        target.set(null);
        try {
            worker.submit(() -> {
                if (dragger != null) dragger.release();
                garment = null;
                dragger = null;
            }).get(5, TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        } catch (java.util.concurrent.ExecutionException | java.util.concurrent.TimeoutException
                 | java.util.concurrent.RejectedExecutionException e) {
            // the worker is stuck or gone: it shows nothing of another garment (the view shows the one it is given)
        }
    }

    /** Mouse-up after a grab that never moved: the drag ends, nothing settles. */
    void drop() {
        target.set(null);
        worker.execute(() -> {
            if (dragger != null) dragger.release();
        });
    }

    /** Ends the worker (the window closes). */
    void shutDown() {
        worker.shutdownNow();
    }

    /** One event toward the latest target; queues the next while it is not reached. */
    private void step() {
        stepQueued.set(false);
        float[] t = target.get();
        if (t == null || dragger == null || !dragger.dragging()) return;
        boolean reached = advance(t);
        sink.moved(garment, pos);
        if (!reached && stepQueued.compareAndSet(false, true)) worker.execute(this::step);
    }

    /** One drag event of at most {@link #MAX_STEP} toward t; true when it got there. */
    private boolean advance(float[] t) {
        boolean[] reached = new boolean[1];
        garment.edit((s, relaxer) -> {
            int r = 3 * dragger.tree().root;
            float dx = t[0] - s.pos[r], dy = t[1] - s.pos[r + 1], dz = t[2] - s.pos[r + 2];
            float len = (float) Math.sqrt(dx * dx + dy * dy + dz * dz);
            // a pinned grab moves nothing: there is nothing to catch up with
            reached[0] = len <= MAX_STEP || dragger.tree().count == 0;
            float f = reached[0] ? 1 : MAX_STEP / len;
            dragger.moveBy(s, f * dx, f * dy, f * dz);
        }, pos);
        return reached[0];
    }
}
