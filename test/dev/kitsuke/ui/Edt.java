package dev.kitsuke.ui;

import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.SwingUtilities;

/** Runs test code on the Swing event thread and hands back its result or its exception. */
public final class Edt {
    private Edt() {
    }

    /**
     * @param c   what to run
     * @param <T> its result type
     * @return its result
     * @throws Exception what it threw
     */
    public static <T> T call(Callable<T> c) throws Exception {
        AtomicReference<T> r = new AtomicReference<>();
        AtomicReference<Exception> err = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            try {
                r.set(c.call());
            } catch (Exception e) {
                err.set(e);
            }
        });
        if (err.get() != null) throw err.get();
        return r.get();
    }
}
