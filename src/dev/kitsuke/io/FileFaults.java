package dev.kitsuke.io;

import java.io.FileNotFoundException;
import java.io.IOException;
import java.nio.file.AccessDeniedException;
import java.nio.file.FileAlreadyExistsException;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.NotDirectoryException;
import java.nio.file.Path;
import java.util.Locale;

/**
 * Turns a failure to read or write a user's file into a {@link BadInputException} in words: {@code <path>: no such
 * file}, {@code <path>: cannot read (permission denied)}, {@code <path>: cannot write (is a folder)}; never the name of
 * an exception class or a temporary file.
 */
public final class FileFaults {
    private FileFaults() {
    }

    /**
     * Reads a whole file.
     *
     * @param file the file
     * @return its bytes
     * @throws BadInputException when it is missing, a folder, or cannot be read
     */
    public static byte[] readAll(Path file) {
        requireFile(file);
        try {
            return Files.readAllBytes(file);
        } catch (IOException e) {
            throw reading(file.toString(), e);
        }
    }

    /**
     * @param file a file to be read
     * @return file
     * @throws BadInputException when it is a folder or does not exist
     */
    public static Path requireFile(Path file) {
        if (Files.isDirectory(file)) throw new BadInputException(file.toString(), "is a folder, not a file");
        // notExists, not !exists: a file behind a folder that cannot be read is not known to be missing,
        // and reading it then says why
        if (Files.notExists(file)) throw new BadInputException(file.toString(), "no such file");
        return file;
    }

    /**
     * @param file the file that could not be read, as the user named it
     * @param e    why
     * @return {@code <file>: no such file}, or {@code <file>: cannot read (<reason>)}
     */
    public static BadInputException reading(String file, IOException e) {
        if (e instanceof NoSuchFileException || e instanceof FileNotFoundException) return new BadInputException(file, "no such file");
        return new BadInputException(file, "cannot read (" + inWords(e) + ")");
    }

    /**
     * @param file the file that could not be written, as the user named it
     * @param e    why
     * @return {@code <file>: cannot write (<reason>)}
     */
    public static BadInputException writing(Path file, IOException e) {
        if (Files.isDirectory(file)) return new BadInputException(file.toString(), "is a folder, not a file");
        Path dir = file.toAbsolutePath().getParent();
        // a missing file while writing is the folder refusing new files (or vanishing), not the target
        if (e instanceof NoSuchFileException && dir != null) {
            return new BadInputException(file.toString(), "cannot write (no new file can be made in " + dir + ")");
        }
        // making the folders on the way found a file in the way, as checkWritable says it
        if (e instanceof FileAlreadyExistsException f && f.getFile() != null && !Files.isDirectory(Path.of(f.getFile()))) {
            return new BadInputException(file.toString(), "cannot write (" + f.getFile() + " is not a folder)");
        }
        return new BadInputException(file.toString(), "cannot write (" + inWords(e) + ")");
    }

    /**
     * @param folder the folder that could not be filled, as the user named it
     * @param e      why
     * @return {@code <folder>: cannot write (<reason>)}
     */
    public static BadInputException writingFolder(Path folder, IOException e) {
        Path parent = folder.toAbsolutePath().getParent();
        if (e instanceof NoSuchFileException && parent != null) {
            return new BadInputException(folder.toString(), "cannot write (no new folder can be made in " + parent + ")");
        }
        return new BadInputException(folder.toString(), "cannot write (" + inWords(e) + ")");
    }

    /** Writes a file (through {@link AtomicFiles}, say). */
    @FunctionalInterface
    public interface Writing {
        /** @throws IOException when the file cannot be written */
        void run() throws IOException;
    }

    /**
     * Runs a write, naming the file in words when it fails.
     *
     * @param file    the file the write makes
     * @param writing the write
     * @throws BadInputException when it fails
     */
    public static void write(Path file, Writing writing) {
        try {
            writing.run();
        } catch (IOException e) {
            throw writing(file, e);
        }
    }

    /**
     * Checks, before any work, that a file can be made where it is asked for: its nearest existing folder takes a
     * new file (a probe made and removed at once). Nothing else is left behind.
     *
     * @param file the file to be written
     * @throws BadInputException when it is a folder or no file can be made there
     */
    public static void checkWritable(Path file) {
        if (Files.isDirectory(file)) throw new BadInputException(file.toString(), "is a folder, not a file");
        Path dir = existingAncestor(file.toAbsolutePath());
        if (dir == null) return;
        if (!Files.isDirectory(dir)) throw new BadInputException(file.toString(), "cannot write (" + dir + " is not a folder)");
        probe(dir, file.toString());
    }

    /**
     * @param path an absolute path
     * @return its nearest ancestor that exists (a folder or not), or null when none does
     */
    public static Path existingAncestor(Path path) {
        Path d = path.getParent();
        while (d != null && !Files.exists(d)) d = d.getParent();
        return d;
    }

    /** Makes and removes a file in dir, to learn before any work whether dir takes new files. */
    static void probe(Path dir, String where) {
        try {
            Files.delete(Files.createTempFile(dir, ".kitsuke-probe.", ".tmp"));
        } catch (NoSuchFileException e) {
            throw new BadInputException(where, "cannot write (no new file can be made in " + dir + ")");
        } catch (IOException e) {
            throw new BadInputException(where, "cannot write (" + inWords(e) + ")");
        }
    }

    /** The reason of an I/O failure in a few lower-case words, without paths or class names. */
    static String inWords(IOException e) {
        if (e instanceof AccessDeniedException) return "permission denied";
        if (e instanceof NotDirectoryException) return "a folder on the way is a file";
        if (e instanceof NoSuchFileException) return "no such file or folder";
        String reason = e instanceof FileSystemException f ? f.getReason() : e.getMessage();
        if (reason == null || reason.isBlank()) return "input/output error";
        reason = reason.strip();
        if (reason.equalsIgnoreCase("Is a directory")) return "is a folder";
        if (reason.equalsIgnoreCase("Not a directory")) return "a folder on the way is a file";
        return reason.substring(0, 1).toLowerCase(Locale.ROOT) + reason.substring(1);
    }
}
