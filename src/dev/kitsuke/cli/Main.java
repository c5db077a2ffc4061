package dev.kitsuke.cli;

import dev.kitsuke.io.BadInputException;
import java.io.PrintWriter;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;

/**
 * The {@code kitsuke} command: the GUI with no argument, sub-commands for headless work.
 * A user's mistake (a bad file, a bad argument) prints one line on stderr and exits with status 2.
 */
@Command(name = "kitsuke", mixinStandardHelpOptions = true, version = "Kitsuke 0.1.0",
        description = "Dress 3D characters with 2D garment patterns. With no command, opens the window.",
        subcommands = {CommandLine.HelpCommand.class})
public final class Main implements Callable<Integer> {
    /** Exit status for bad input. */
    public static final int EXIT_BAD_INPUT = 2;

    /**
     * @param args command-line arguments
     */
    public static void main(String[] args) {
        System.exit(run(args, new PrintWriter(System.out, true), new PrintWriter(System.err, true)));
    }

    /**
     * Runs the command line without exiting, for tests.
     *
     * @param args the arguments
     * @param out  standard output
     * @param err  standard error
     * @return the exit status
     */
    public static int run(String[] args, PrintWriter out, PrintWriter err) {
        CommandLine cl = new CommandLine(new Main());
        cl.setOut(out);
        cl.setErr(err);
        cl.setExecutionExceptionHandler((ex, line, parsed) -> {
            if (ex instanceof BadInputException) {
                line.getErr().println(ex.getMessage());
                return EXIT_BAD_INPUT;
            }
            throw ex;
        });
        cl.setParameterExceptionHandler((ex, a) -> {
            ex.getCommandLine().getErr().println(ex.getMessage());
            return EXIT_BAD_INPUT;
        });
        return cl.execute(args);
    }

    @Override
    public Integer call() {
        System.err.println("kitsuke: the window is not built yet");
        return 1;
    }
}
