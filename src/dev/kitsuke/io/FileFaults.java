package dev.kitsuke.io;

import java.io.FileNotFoundException;
import java.io.IOException;
import java.nio.file.AccessDeniedException;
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
        if (Files.isDirectory(file)) throw new BadInputException(file.toString(), "is a folder, not a file");
        try {
            return Files.readAllBytes(file);
        } catch (IOException e) {
            throw reading(file.toString(), e);
        }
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
        return new BadInputException(file.toString(), "cannot write (" + inWords(e) + ")");
    }

    /** The reason of an I/O failure in a few lower-case words, without paths or class names. */
    static String inWords(IOException e) {
        if (e instanceof AccessDeniedException) return "permission denied";
        if (e instanceof NotDirectoryException) return "a folder on the way is a file";
        String reason = e instanceof FileSystemException f ? f.getReason() : e.getMessage();
        if (reason == null || reason.isBlank()) return "input/output error";
        reason = reason.strip();
        if (reason.equalsIgnoreCase("Is a directory")) return "is a folder";
        if (reason.equalsIgnoreCase("Not a directory")) return "a folder on the way is a file";
        return reason.substring(0, 1).toLowerCase(Locale.ROOT) + reason.substring(1);
    }
}
