package dev.kitsuke.ui;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.FileSystemException;
import java.nio.file.Path;

/**
 * The one line the window shows (status bar, dialog) when a file cannot be read or written, in the words the
 * command line uses ({@link FileFaults}): {@code /tmp/x.kitsuke: cannot write (permission denied)}, never the
 * name of an exception class. A bad file's own {@link BadInputException} speaks for itself. A failure that is
 * no fault of the file's (a defect) says so, and its trace goes to standard error for a report.
 */
final class FailureLines {
    private FailureLines() {
    }

    /**
     * @param file  the file that could not be read, as the user named it
     * @param cause why
     * @return {@code <file>: no such file}, {@code <file>: cannot read (<reason>)}, or a bad file's own line
     */
    static String reading(String file, Throwable cause) {
        Throwable c = unwrapped(cause);
        if (c instanceof BadInputException) return c.getMessage();
        if (c instanceof IOException e) return FileFaults.reading(file, e).getMessage();
        return file + ": cannot read (" + internal(c) + ")";
    }

    /**
     * @param file  the file that could not be written
     * @param cause why
     * @return {@code <file>: cannot write (<reason>)}, or a bad input's own line
     */
    static String writing(Path file, Throwable cause) {
        Throwable c = unwrapped(cause);
        if (c instanceof BadInputException) return c.getMessage();
        if (c instanceof IOException e) return FileFaults.writing(file, e).getMessage();
        return file + ": cannot write (" + internal(c) + ")";
    }

    /**
     * @param e        an I/O failure
     * @param fallback what to call the file when the failure does not name it
     * @return the file it names (a {@link FileSystemException}'s), else fallback
     */
    static String fileOf(IOException e, String fallback) {
        return e instanceof FileSystemException f && f.getFile() != null ? f.getFile() : fallback;
    }

    private static Throwable unwrapped(Throwable cause) {
        return cause instanceof UncheckedIOException u && u.getCause() != null ? u.getCause() : cause;
    }

    /** Not the file's fault: the trace goes to standard error, the line says where to find it. */
    private static String internal(Throwable c) {
        c.printStackTrace();
        return "an internal error; the details are on standard error";
    }
}
