package dev.kitsuke.ui;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.SolverThreads;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.Wrapper;
import java.util.ArrayList;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * Wraps a small garment once in the background when the first window opens, and forgets it: the first
 * Wrap a user asks for then runs compiled code instead of waiting for the compiler (measured on the
 * default T-shirt at 1 cm: about 4 s for the first wrap of a program, 2 s once the solver has run).
 * It relaxes on solver threads of its own, as the window's wraps do, so that the code they run is the
 * code compiled. A daemon thread; a wrap asked for meanwhile shares the processors with it for a second
 * or two.
 */
final class SolverWarmUp {
    /** Edge length of the warm-up garment (the sleeveless top), metres: coarse, a second or two. */
    static final double EDGE_LENGTH = 0.035;
    private static final AtomicBoolean STARTED = new AtomicBoolean();

    private SolverWarmUp() {
    }

    /** Starts the warm-up unless this program has started it before. */
    static void startOnce() {
        if (!STARTED.compareAndSet(false, true)) return;
        Thread t = new Thread(SolverWarmUp::run, "kitsuke-warm-up");
        t.setDaemon(true);
        t.start();
    }

    private static void run() {
        try (SolverThreads threads = SolverThreads.ofProcessors()) {
            Body body = BodyLoader.loadDefault(new ArrayList<>());
            DefaultScene s = DefaultScene.sleevelessTop();
            Wrapper.wrap(WrapRequest.of(body, BoneSet.fit(body), s.pattern(), s.bodyStrokes(), EDGE_LENGTH), WrapListener.NONE, threads);
        } catch (RuntimeException e) {
            // a warm-up that fails changes nothing the user sees: the first wrap is only slower
        }
    }
}
