package dev.kitsuke.ui;

import dev.kitsuke.cloth.ClothQuality;

/**
 * Relaxes the garment continuously on a background thread while it is on (the Relax toggle):
 * bursts of a few iterations, each followed by the positions for the view, at most about 30 bursts a
 * second, and the quality figures about twice a second (they cost more than a burst). A run, from
 * start to stop, is one edit of the garment: the loop keeps a snapshot of where it started and hands
 * it to its {@link Recorder} when it stops.
 */
final class RelaxLoop {
    /** Iterations per burst. */
    static final int BURST = 5;
    private static final long FRAME_NANOS = 33_000_000L;
    private static final long MEASURE_NANOS = 500_000_000L;

    /** Hears the loop, on its thread. */
    interface Sink {
        /** @param pos #V*3 positions after a burst (the loop's buffer: copy it before the next burst) */
        void positions(float[] pos);

        /** @param q the figures measured just now */
        void measured(ClothQuality q);
    }

    /** Hears of every run that ended (event thread). */
    interface Recorder {
        /**
         * @param garment the garment relaxed
         * @param from    a snapshot of it where the run started (or was last {@link #restart restarted})
         */
        void ran(Garment garment, Garment.Snapshot from);
    }

    private final Recorder recorder;
    private volatile boolean running;
    private Thread thread;
    private Garment relaxing;
    private Garment.Snapshot from;

    /** @param recorder told of each run when it stops */
    RelaxLoop(Recorder recorder) {
        this.recorder = recorder;
    }

    /**
     * Starts relaxing (stops a loop that runs).
     *
     * @param garment the garment
     * @param sink    where the results go
     */
    void start(Garment garment, Sink sink) {
        stop();
        relaxing = garment;
        from = garment.snapshot();
        running = true;
        thread = new Thread(() -> loop(garment, sink), "kitsuke-relax");
        thread.setDaemon(true);
        thread.start();
    }

    /** Stops relaxing, waits for the burst under way to end, and tells the recorder of the run. */
    void stop() {
        running = false;
        Thread t = thread;
        thread = null;
        if (t == null) return;
        try {
            t.join();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        Garment g = relaxing;
        Garment.Snapshot start = from;
        relaxing = null;
        from = null;
        recorder.ran(g, start);
    }

    /**
     * Lets another edit of the garment in while it relaxes: the run so far ends where that edit began,
     * and the run goes on from where it ended.
     *
     * @param garment the garment edited
     * @param at      a snapshot of it after the edit, where the run goes on from
     * @return the snapshot of where the run so far started, or null when this garment is not relaxing
     */
    Garment.Snapshot restart(Garment garment, Garment.Snapshot at) {
        if (thread == null || relaxing != garment) return null;
        Garment.Snapshot start = from;
        from = at;
        return start;
    }

    /** @return whether it is relaxing */
    boolean running() {
        return running;
    }

    private void loop(Garment garment, Sink sink) {
        float[] pos = new float[garment.model().vertexCount * 3];
        long lastMeasure = System.nanoTime();
        while (running) {
            long start = System.nanoTime();
            sink.positions(garment.relax(BURST, pos));
            if (start - lastMeasure > MEASURE_NANOS) {
                sink.measured(garment.measure());
                lastMeasure = System.nanoTime();
            }
            long rest = FRAME_NANOS - (System.nanoTime() - start);
            if (rest > 0) {
                try {
                    Thread.sleep(rest / 1_000_000L, (int) (rest % 1_000_000L));
                } catch (InterruptedException e) {
                    return;
                }
            }
        }
        // the figures as the garment was left
        sink.measured(garment.measure());
    }
}
