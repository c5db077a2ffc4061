package dev.kitsuke.project;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.HashSet;
import java.util.Set;

/**
 * A window's hold on the recovery file it autosaves to, so that no other window offers that file as
 * lost work (or deletes it when the user declines): an operating-system lock on a companion file
 * {@code NAME.kitsuke.recovery.lock}, which the system releases when the process ends, a crash
 * included. A lock this process holds is also noted in memory: on Linux, closing any channel of a
 * file drops the process's locks on it, so {@link #held} never opens a file this process holds. Every
 * operation takes one process-wide monitor, so that note and the locks always agree. Thread-safe.
 */
public final class RecoveryLock implements AutoCloseable {
    /** What a lock file's name adds to its recovery file's. */
    public static final String SUFFIX = ".lock";
    /** The recovery files this process holds, normalised absolute paths; also the monitor of every operation. */
    private static final Set<Path> HELD = new HashSet<>();
    private Path recovery;
    private FileChannel channel;

    /**
     * Holds the lock of a recovery file, letting go of the one held before when it is another file.
     *
     * @param file the recovery file
     * @return whether this window holds it now (false: another window does, or its folder cannot be written)
     */
    public boolean hold(Path file) {
        synchronized (HELD) {
            return holdLocked(file.toAbsolutePath().normalize());
        }
    }

    private boolean holdLocked(Path r) {
        if (r.equals(recovery)) return true;
        closeLocked();
        if (!HELD.add(r)) return false;
        FileChannel c = null;
        try {
            Files.createDirectories(r.getParent());
            c = FileChannel.open(lockFile(r), StandardOpenOption.CREATE, StandardOpenOption.WRITE);
            FileLock l = c.tryLock();
            if (l != null) {
                channel = c;
                recovery = r;
                return true;
            }
        } catch (IOException | OverlappingFileLockException e) {
            // another window holds it, or its folder takes no file: not held
        }
        HELD.remove(r);
        if (c != null) {
            try {
                c.close();
            } catch (IOException e) {
                // it held no lock
            }
        }
        return false;
    }

    /** @return the recovery file held, or null */
    public Path holding() {
        synchronized (HELD) {
            return recovery;
        }
    }

    /** Lets go of the recovery file held, if any, and deletes its lock file. */
    @Override
    public void close() {
        synchronized (HELD) {
            closeLocked();
        }
    }

    private void closeLocked() {
        if (recovery == null) return;
        try {
            Files.deleteIfExists(lockFile(recovery));
        } catch (IOException e) {
            // a lock file left behind is not held once the channel is closed
        }
        try {
            channel.close();
        } catch (IOException e) {
            // closing releases the lock either way
        }
        HELD.remove(recovery);
        recovery = null;
        channel = null;
    }

    /**
     * Whether a window, of this process or another, holds a recovery file now.
     *
     * @param file the recovery file
     * @return true while some window autosaves there
     */
    public static boolean held(Path file) {
        synchronized (HELD) {
            return heldLocked(file.toAbsolutePath().normalize());
        }
    }

    private static boolean heldLocked(Path r) {
        if (HELD.contains(r)) return true;
        try (FileChannel c = FileChannel.open(lockFile(r), StandardOpenOption.WRITE)) {
            FileLock l = c.tryLock();
            if (l == null) return true;
            l.release();
            return false;
        } catch (NoSuchFileException e) {
            return false;
        } catch (IOException | OverlappingFileLockException e) {
            // a lock file we cannot open for writing: not ours to judge, so not offered
            return true;
        }
    }

    /**
     * Deletes the lock file a crashed window left beside its recovery file (nothing when a window holds it).
     *
     * @param file the recovery file
     */
    public static void deleteLeftOver(Path file) {
        synchronized (HELD) {
            Path r = file.toAbsolutePath().normalize();
            if (heldLocked(r)) return;
            try {
                Files.deleteIfExists(lockFile(r));
            } catch (IOException e) {
                // litter at worst: a lock file nobody holds hides nothing
            }
        }
    }

    private static Path lockFile(Path recovery) {
        return recovery.resolveSibling(recovery.getFileName() + SUFFIX);
    }
}
