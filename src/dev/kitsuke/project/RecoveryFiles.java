package dev.kitsuke.project;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.FileTime;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;

/**
 * Recovery files, where autosave keeps unsaved work: a project file named {@code NAME.kitsuke.recovery}
 * beside a saved project, or {@code untitled-ID.kitsuke.recovery} in a per-user folder for a project
 * never saved. A clean save or close deletes it; one found at the next start is work that was lost.
 * They are ordinary project files (written atomically), read with {@link ProjectReader}. The window
 * that writes one holds it ({@link RecoveryLock}), so another window does not take it for lost work.
 */
public final class RecoveryFiles {
    /** What a recovery file's name adds to its project's. */
    public static final String SUFFIX = ".recovery";
    private static final String UNTITLED = "untitled-";

    private RecoveryFiles() {
    }

    /** @return the per-user folder for recovery files of unsaved projects: {@code ~/.kitsuke/recovery} */
    public static Path userDirectory() {
        return Path.of(System.getProperty("user.home"), ".kitsuke", "recovery");
    }

    /**
     * @param projectFile a saved project
     * @return its recovery file, beside it
     */
    public static Path beside(Path projectFile) {
        return projectFile.resolveSibling(projectFile.getFileName() + SUFFIX);
    }

    /**
     * @param userDirectory the per-user folder
     * @param id            what tells this window's file from another's (the process id)
     * @return the recovery file for an unsaved project
     */
    public static Path untitled(Path userDirectory, long id) {
        return userDirectory.resolve(UNTITLED + id + Project.EXTENSION + SUFFIX);
    }

    /**
     * @param recovery a recovery file
     * @return the project it recovers, or null for an unsaved project's
     */
    public static Path projectOf(Path recovery) {
        String n = recovery.getFileName().toString();
        if (!n.endsWith(SUFFIX) || n.startsWith(UNTITLED)) return null;
        return recovery.resolveSibling(n.substring(0, n.length() - SUFFIX.length()));
    }

    /**
     * Writes a recovery file atomically.
     *
     * @param project  the work to keep
     * @param recovery where
     * @throws IOException when it cannot be written
     */
    public static void write(Project project, Path recovery) throws IOException {
        ProjectWriter.write(project, recovery);
    }

    /**
     * The recovery files left over: those in the per-user folder and those beside the given projects
     * that no open window holds ({@link RecoveryLock}), newest first (ties by name), each once.
     *
     * @param userDirectory the per-user folder (need not exist)
     * @param projects      projects to look beside (recent files)
     * @param skip          a file not to report (this window's own), or null
     * @return the files found
     */
    public static List<Path> find(Path userDirectory, List<Path> projects, Path skip) {
        Set<Path> found = new LinkedHashSet<>();
        if (Files.isDirectory(userDirectory)) {
            try (DirectoryStream<Path> s = Files.newDirectoryStream(userDirectory, "*" + Project.EXTENSION + SUFFIX)) {
                for (Path p : s) if (Files.isRegularFile(p)) found.add(p.toAbsolutePath().normalize());
            } catch (IOException e) {
                // an unreadable folder holds nothing we can offer
            }
        }
        for (Path p : projects) {
            Path r = beside(p.toAbsolutePath().normalize());
            if (Files.isRegularFile(r)) found.add(r);
        }
        if (skip != null) found.remove(skip.toAbsolutePath().normalize());
        // another window, still open, autosaves there: its work is not lost
        found.removeIf(RecoveryLock::held);
        List<Path> out = new ArrayList<>(found);
        out.sort(Comparator.comparing(RecoveryFiles::modified).reversed().thenComparing(Path::toString));
        return out;
    }

    private static FileTime modified(Path p) {
        try {
            return Files.getLastModifiedTime(p);
        } catch (IOException e) {
            return FileTime.fromMillis(0);
        }
    }

    /**
     * Deletes a window's recovery file (after a clean save or close) unless another open window holds it
     * (the same project open twice: the other's unsaved work is there).
     *
     * @param recovery the file
     * @param own      the window's own hold
     * @return whether a file was deleted
     */
    public static boolean deleteOwn(Path recovery, RecoveryLock own) {
        if (!recovery.toAbsolutePath().normalize().equals(own.holding()) && RecoveryLock.held(recovery)) return false;
        return delete(recovery);
    }

    /**
     * Deletes a recovery file (after a clean save or close, or when the user declines to recover it).
     *
     * @param recovery the file; nothing happens when it is not there
     * @return whether a file was deleted
     */
    public static boolean delete(Path recovery) {
        try {
            return Files.deleteIfExists(recovery);
        } catch (IOException e) {
            return false;
        } finally {
            RecoveryLock.deleteLeftOver(recovery);
        }
    }
}
