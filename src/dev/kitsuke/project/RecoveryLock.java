package dev.kitsuke.project;

import java.io.IOException;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;

/**
 * A window's hold on the recovery file it autosaves to, so that no other window offers that file as
 * lost work (or deletes it when the user declines): an operating-system lock on a companion file
 * {@code NAME.kitsuke.recovery.lock}, which the system releases when the process ends, a crash
 * included. A lock this process holds is also noted in memory: on Linux, closing any channel of a
 * file drops the process's locks on it, so {@link #held} never opens a file this process holds.
 * Thread-safe.
 */
public final class RecoveryLock implements AutoCloseable {
    /** What a lock file's name adds to its recovery file's. */
    public static final String SUFFIX = ".lock";
    /** The recovery files this process holds, normalised absolute paths. */
    private static final Set<Path> HELD = ConcurrentHashMap.newKeySet();
    private Path recovery;
    private FileChannel channel;

    /**
     * Holds the lock of a recovery file, letting go of the one held before when it is another file.
     *
     * @param file the recovery file
     * @return whether this window holds it now (false: another window does, or its folder cannot be written)
     */
    public synchronized boolean hold(Path file) {
        Path r = file.toAbsolutePath().normalize();
        if (r.equals(recovery)) return true;
        close();
        if (!HELD.add(r)) return false;
        try {
            Files.createDirectories(r.getParent());
            FileChannel c = FileChannel.open(lockFile(r), StandardOpenOption.CREATE, StandardOpenOption.WRITE);
            FileLock l = c.tryLock();
            if (l == null) {
                c.close();
                HELD.remove(r);
                return false;
            }
            channel = c;
            recovery = r;
            return true;
        } catch (IOException | OverlappingFileLockException e) {
            HELD.remove(r);
            return false;
        }
    }

    /** @return the recovery file held, or null */
    public synchronized Path holding() {
        return recovery;
    }

    /** Lets go of the recovery file held, if any, and deletes its lock file. */
    @Override
    public synchronized void close() {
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
        Path r = file.toAbsolutePath().normalize();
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
        if (held(file)) return;
        try {
            Files.deleteIfExists(lockFile(file.toAbsolutePath().normalize()));
        } catch (IOException e) {
            // litter at worst: a lock file nobody holds hides nothing
        }
    }

    private static Path lockFile(Path recovery) {
        return recovery.resolveSibling(recovery.getFileName() + SUFFIX);
    }
}
