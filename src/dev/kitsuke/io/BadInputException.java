package dev.kitsuke.io;

/**
 * A user's input (a file, an argument, a stroke, an edit) that cannot be used.
 * <p>
 * The message is one line that names where the fault is ("body.obj:12") and what it is
 * ("face index 40 out of range 1..39"). Callers show it as it is; it is never a programming error,
 * so the command line prints it without a stack trace and exits with status 2.
 */
public class BadInputException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    private final String where;
    private final String reason;

    /**
     * @param where  what and where: a file and line, an element, an argument name
     * @param reason what is wrong, in a few words
     */
    public BadInputException(String where, String reason) {
        super(where + ": " + reason);
        this.where = where;
        this.reason = reason;
    }

    /** @return the place of the fault, for example {@code body.obj:12} */
    public String where() {
        return where;
    }

    /** @return what is wrong, without the place */
    public String reason() {
        return reason;
    }
}
