package dev.kitsuke.export;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;

/**
 * Checks a file the user asked to export to, before any work is done: it must end with the format's
 * extension and must not be a folder; the folder it goes in must be a folder when it exists.
 */
public final class ExportTarget {
    private ExportTarget() {
    }

    /**
     * @param file  the target file
     * @param ext   its extension, lower case with the dot ({@code .obj})
     * @param where what to name in the message ({@code --obj})
     * @return file
     * @throws BadInputException naming where and the fault
     */
    public static Path check(Path file, String ext, String where) {
        if (Files.isDirectory(file)) throw new BadInputException(where, "'" + file + "' is a folder, not a file");
        Path name = file.getFileName();
        if (name == null || !name.toString().toLowerCase(Locale.ROOT).endsWith(ext) || name.toString().length() == ext.length()) {
            throw new BadInputException(where, "'" + file + "' is not a " + ext + " file name");
        }
        Path d = FileFaults.existingAncestor(file.toAbsolutePath());
        if (d != null && !Files.isDirectory(d)) throw new BadInputException(where, "'" + d + "' is not a folder");
        return file;
    }

    /**
     * @param file a file name
     * @param ext  the extension to give it, lower case with the dot
     * @return file, with ext added when its name does not end with it (any case)
     */
    public static Path withExtension(Path file, String ext) {
        String n = file.getFileName().toString();
        return n.toLowerCase(Locale.ROOT).endsWith(ext) ? file : file.resolveSibling(n + ext);
    }
}
