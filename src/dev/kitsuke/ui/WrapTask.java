package dev.kitsuke.ui;

import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.PatternMesh;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import dev.kitsuke.wrap.Wrapper;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.CancellationException;
import java.util.concurrent.ExecutionException;
import java.util.function.Supplier;
import javax.swing.SwingWorker;

/**
 * Runs a wrap off the event thread. While it grows, the placed part of the garment goes to the view
 * about {@value #FRAMES_PER_SECOND} times a second (copies, so the wrap goes on changing its own
 * arrays); Cancel stops it at the next ring or relaxation step. Nothing outside the result changes,
 * so a cancelled or refused wrap leaves the scene as it was.
 */
final class WrapTask extends SwingWorker<WrapResult, WrapTask.Frame> {
    /** How often the growth is shown. */
    static final int FRAMES_PER_SECOND = 10;

    /**
     * What the view shows of a wrap under way.
     *
     * @param phase    what is going on
     * @param fraction how far, in [0, 1]
     * @param tri      #F'*3 the placed triangles
     * @param pos      #V*3 positions (only those of placed vertices mean anything)
     */
    record Frame(String phase, double fraction, int[] tri, float[] pos) {
    }

    /** Where the wrap's news goes, on the event thread. */
    interface View {
        /** @param f the growth so far */
        void frame(Frame f);

        /** @param r the dressed garment */
        void finished(WrapResult r);

        /** @param message why the strokes cannot give a wrap, one line */
        void refused(String message);

        /** The user cancelled. */
        void cancelled();

        /** @param t an unexpected failure */
        void failed(Throwable t);
    }

    private final Supplier<WrapRequest> request;
    private final View view;
    private final SolverThreads threads;
    private volatile boolean cancelRequested;
    private volatile int[] meshTri;
    private long lastFrame;

    /**
     * @param request makes the request, on the worker thread (it may fit bones)
     * @param view    told on the event thread
     * @param threads the threads to relax on, or null for the worker's alone
     */
    WrapTask(Supplier<WrapRequest> request, View view, SolverThreads threads) {
        this.request = request;
        this.view = view;
        this.threads = threads;
    }

    /** Asks the wrap to stop at its next step. */
    void requestCancel() {
        cancelRequested = true;
    }

    @Override
    protected WrapResult doInBackground() {
        return Wrapper.wrap(request.get(), new WrapListener() {
            @Override
            public void meshed(PatternMesh mesh) {
                meshTri = mesh.tri();
            }

            @Override
            public boolean progress(String phase, double fraction, float[] pos, boolean[] placedTri) {
                if (cancelRequested) return false;
                long now = System.nanoTime();
                int[] tri = meshTri;
                if (tri != null && now - lastFrame > 1_000_000_000L / FRAMES_PER_SECOND) {
                    lastFrame = now;
                    publish(new Frame(phase, fraction, placed(tri, placedTri), pos.clone()));
                }
                return true;
            }
        }, threads);
    }

    /** The placed triangles of tri (all of them when placedTri is null). */
    private static int[] placed(int[] tri, boolean[] placedTri) {
        if (placedTri == null) return tri;
        int[] out = new int[tri.length];
        int n = 0;
        for (int f = 0; f < placedTri.length; f++) {
            if (!placedTri[f]) continue;
            System.arraycopy(tri, 3 * f, out, n, 3);
            n += 3;
        }
        return Arrays.copyOf(out, n);
    }

    @Override
    protected void process(List<Frame> chunks) {
        if (!cancelRequested) view.frame(chunks.get(chunks.size() - 1));
    }

    @Override
    protected void done() {
        try {
            view.finished(get());
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof CancellationException) {
                view.cancelled();
            } else if (cause instanceof BadInputException) {
                view.refused(cause.getMessage());
            } else {
                view.failed(cause);
            }
        } catch (CancellationException e) {
            view.cancelled();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
