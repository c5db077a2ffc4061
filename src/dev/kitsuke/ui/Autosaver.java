package dev.kitsuke.ui;

import dev.kitsuke.project.Project;
import dev.kitsuke.project.RecoveryFiles;
import dev.kitsuke.project.RecoveryLock;
import java.io.IOException;
import java.nio.file.Path;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.function.Consumer;
import java.util.function.Supplier;
import javax.swing.SwingUtilities;
import javax.swing.Timer;

/**
 * Keeps unsaved work in a recovery file: every {@link #PERIOD_MS} ms while the window has unsaved
 * changes that are not in the recovery file yet, it gathers the project on the event thread and writes
 * it on its own thread (atomically, so a crash mid-write leaves the previous recovery file), holding
 * the file's {@link RecoveryLock} from the first write on.
 */
final class Autosaver {
    /** How often unsaved work is written, milliseconds. */
    static final int PERIOD_MS = 60_000;

    /** What to save now. */
    interface Source {
        /** @return a token that changes with every change of the work (the last edit), or null */
        Object version();

        /** @return whether there are unsaved changes */
        boolean dirty();

        /**
         * @param target the recovery file
         * @return the project to write there (event thread)
         * @throws IOException when it cannot be gathered
         */
        Project gather(Path target) throws IOException;
    }

    private final Source source;
    private final Supplier<Path> target;
    private final Consumer<String> report;
    private final RecoveryLock lock;
    private final Timer timer;
    private final ExecutorService writer = Executors.newSingleThreadExecutor(r -> {
        Thread t = new Thread(r, "kitsuke-autosave");
        t.setDaemon(true);
        return t;
    });
    private Object saved = new Object();
    /** The file another window holds, whose skipped autosave was said already (writer thread), or null. */
    private Path skipping;

    /**
     * @param source what to save
     * @param target where: this window's recovery file
     * @param report told one line when a write fails (event thread)
     * @param lock   held on the file written to, so another window does not offer it as lost work
     */
    Autosaver(Source source, Supplier<Path> target, Consumer<String> report, RecoveryLock lock) {
        this.source = source;
        this.target = target;
        this.report = report;
        this.lock = lock;
        timer = new Timer(PERIOD_MS, e -> saveNow());
        timer.setRepeats(true);
    }

    void start() {
        timer.start();
    }

    /** Stops for good (the window closes); a write under way finishes first (up to 5 s). */
    void stop() {
        timer.stop();
        writer.shutdown();
        try {
            writer.awaitTermination(5, java.util.concurrent.TimeUnit.SECONDS);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    /** The work was saved or dropped: nothing to recover until it changes again. */
    void reset() {
        saved = source.version();
    }

    /**
     * Writes the recovery file now when there is unsaved work not in it yet (the timer's tick; tests).
     *
     * @return the write under way, or null when there was nothing to write
     */
    java.util.concurrent.Future<?> saveNow() {
        if (writer.isShutdown()) return null;
        Object version = source.version();
        if (!source.dirty() || version == saved && version != null) return null;
        Path to = target.get();
        Project p;
        try {
            p = source.gather(to);
        } catch (IOException | RuntimeException e) {
            report.accept("Autosave failed: " + (e instanceof IOException io ? FailureLines.reading(FailureLines.fileOf(io, "the body file"), io)
                    : FailureLines.writing(to, e)));
            return null;
        }
        saved = version;
        return writer.submit(() -> {
            if (!lock.hold(to)) {
                // said once for the file: the other window may stay open for hours
                boolean first = !to.equals(skipping);
                skipping = to;
                retry(first ? "Autosave skipped: another open window autosaves to " + to + " (save this work under a name of its own)" : null);
                return;
            }
            skipping = null;
            try {
                RecoveryFiles.write(p, to);
            } catch (IOException e) {
                retry("Autosave failed: " + FailureLines.writing(to, e));
            }
        });
    }

    /** A write that did not happen: said (unless line is null), and tried again at the next tick (the work is still not kept). */
    private void retry(String line) {
        SwingUtilities.invokeLater(() -> {
            saved = new Object();
            if (line != null) report.accept(line);
        });
    }
}
