package dev.kitsuke.io;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryNotEmptyException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.attribute.PosixFileAttributeView;
import java.nio.file.attribute.PosixFilePermissions;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.stream.Stream;

/**
 * An output folder whose files appear together or not at all: they are written into a hidden staging
 * folder beside the target and moved in by {@link #commit()}. Closing without a commit removes the
 * staging folder, so a failed run leaves the target as it was: not created, or with its old files.
 * <p>
 * A target that does not exist yet is made by renaming the staging folder onto it (one atomic step);
 * into an existing target each file is moved atomically, replacing its old version, and files the run
 * did not write are kept. Missing parent folders of the target are created only on commit.
 * <pre>
 * try (OutputFolder out = OutputFolder.stage(dir)) {
 *     AtomicFiles.write(out.file("metrics.json"), bytes);
 *     out.commit();
 * }
 * </pre>
 * A program stopped before the commit (interrupted, or killed with a signal that lets it shut down)
 * removes the staging folder on its way out; one stopped during the commit finishes it first.
 */
public final class OutputFolder implements AutoCloseable {
    private final Path target;
    private final Path staging;
    private boolean committed;
    /** Removes the staging folder when the program is stopped (Ctrl+C, kill) before a commit or close. */
    private final Thread onExit;

    private OutputFolder(Path target, Path staging) {
        this.target = target;
        this.staging = staging;
        onExit = new Thread(this::removeStaging, "remove " + staging.getFileName());
        Runtime.getRuntime().addShutdownHook(onExit);
    }

    /**
     * Makes the staging folder for a target folder.
     *
     * @param target the folder to fill
     * @return the open output folder
     * @throws BadInputException when the target exists and is not a folder
     * @throws IOException       when the staging folder cannot be made
     */
    public static OutputFolder stage(Path target) throws IOException {
        Path t = target.toAbsolutePath().normalize();
        Path base = check(target);
        String name = t.getFileName() == null ? "out" : t.getFileName().toString();
        Path staging = Files.createTempDirectory(base, "." + name + ".");
        try {
            if (Files.getFileStore(staging).supportsFileAttributeView(PosixFileAttributeView.class)) {
                Files.setPosixFilePermissions(staging, PosixFilePermissions.fromString("rwxr-xr-x"));
            }
        } catch (IOException | RuntimeException e) {
            // nothing is staged yet: leave no empty staging folder behind
            Files.deleteIfExists(staging);
            throw e;
        }
        return new OutputFolder(t, staging);
    }

    /**
     * Checks that a folder can be a target, leaving nothing behind (a probe file is made and removed where the
     * staging goes).
     *
     * @param target the folder to fill
     * @return the nearest existing ancestor of the target, where staging happens
     * @throws BadInputException when the target exists and is not a folder, no ancestor of it exists, or no file
     *                           can be made where the staging goes
     */
    public static Path check(Path target) {
        Path t = target.toAbsolutePath().normalize();
        if (Files.exists(t) && !Files.isDirectory(t)) throw new BadInputException(target.toString(), "is a file, not a folder");
        // stage in the nearest existing ancestor, so the final move is a rename on one file system
        Path base = FileFaults.existingAncestor(t);
        if (base == null) throw new BadInputException(target.toString(), "has no existing parent folder");
        if (!Files.isDirectory(base)) throw new BadInputException(target.toString(), "lies inside " + base + ", which is not a folder");
        FileFaults.probe(base, target.toString());
        return base;
    }

    /** @return the staging folder: write the files here, then {@link #commit()} */
    public Path staging() {
        return staging;
    }

    /** @return the target folder (absolute) */
    public Path target() {
        return target;
    }

    /**
     * @param name a file name (no folder part)
     * @return where to write that file before the commit
     * @throws IllegalArgumentException when the name has a folder part
     */
    public Path file(String name) {
        Path p = staging.resolve(name);
        if (!p.getParent().equals(staging)) throw new IllegalArgumentException("a plain file name is needed, got " + name);
        return p;
    }

    /**
     * Moves the staged files into the target.
     *
     * @throws IOException when the target cannot be made or a file cannot be moved
     * @throws IllegalStateException when called twice
     */
    public synchronized void commit() throws IOException {
        if (committed) throw new IllegalStateException("already committed");
        if (!Files.exists(target)) {
            Files.createDirectories(target.getParent());
            try {
                Files.move(staging, target, StandardCopyOption.ATOMIC_MOVE);
                committed = true;
                return;
            } catch (FileAlreadyExistsException | DirectoryNotEmptyException | AtomicMoveNotSupportedException e) {
                // made meanwhile by someone else, or another file system: move file by file below
                Files.createDirectories(target);
            }
        }
        for (Path f : staged()) {
            Path dest = target.resolve(f.getFileName().toString());
            try {
                Files.move(f, dest, StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(f, dest, StandardCopyOption.REPLACE_EXISTING);
            }
        }
        committed = true;
        Files.deleteIfExists(staging);
    }

    /** The staged files, sorted by name (a fixed order of moves). */
    private List<Path> staged() throws IOException {
        try (Stream<Path> s = Files.list(staging)) {
            List<Path> out = new ArrayList<>(s.sorted(Comparator.comparing(Path::toString)).toList());
            for (Path p : out) {
                if (!Files.isRegularFile(p)) throw new IOException(p + ": only plain files can be staged");
            }
            return out;
        }
    }

    /** Removes the staging folder and what is left in it; the target is not touched. */
    @Override
    public void close() {
        try {
            Runtime.getRuntime().removeShutdownHook(onExit);
        } catch (IllegalStateException e) {
            // the program is stopping: the hook removes the staging folder itself
        }
        removeStaging();
    }

    /** Holds the lock of {@link #commit}: a program stopped during the commit lets it finish, rather than remove files it has yet to move. */
    private synchronized void removeStaging() {
        if (!Files.exists(staging)) return;
        try (Stream<Path> s = Files.walk(staging)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) Files.deleteIfExists(p);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot remove the staging folder " + staging, e);
        }
    }
}
