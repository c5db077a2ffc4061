package dev.kitsuke.cli;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.ui.MainFrame;
import java.awt.GraphicsEnvironment;
import java.awt.event.WindowAdapter;
import java.awt.event.WindowEvent;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import javax.swing.SwingUtilities;
import java.util.concurrent.Callable;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/**
 * The {@code kitsuke} command: the GUI with no argument, sub-commands for headless work.
 * A user's mistake (a bad file, a bad argument) prints one line on stderr and exits with status 2.
 */
@Command(name = "kitsuke", mixinStandardHelpOptions = true, version = "Kitsuke 0.1.0",
        description = "Dress 3D characters with 2D garment patterns. With no command, opens the window (on FILE, when given).",
        subcommands = {CommandLine.HelpCommand.class, RenderCommand.class, PatternInfoCommand.class, BenchCommand.class,
            WrapCommand.class, ExportCommand.class, ReproduceCommand.class})
public final class Main implements Callable<Integer> {
    @Parameters(arity = "0..1", paramLabel = "FILE",
            description = "A file to open in the window: a project (.kitsuke), a sewing pattern (FreeSewing SVG, GarmentCode *_specification.json) or a body (OBJ).")
    Path file;

    /** Exit status for bad input. */
    public static final int EXIT_BAD_INPUT = 2;
    /** Exit status for a fault that is not the user's (a bug): reported on one line. */
    public static final int EXIT_INTERNAL_ERROR = 1;

    /**
     * @param args command-line arguments
     */
    public static void main(String[] args) {
        PrintWriter err = new PrintWriter(System.err, true);
        // a command stopped from outside (Ctrl+C, kill) says so on its way out, for the log that ran it
        Thread stopped = null;
        if (args.length > 0 && new CommandLine(new Main()).getSubcommands().containsKey(args[0])) {
            stopped = new Thread(() -> err.println("kitsuke " + args[0] + ": stopped before it finished"), "kitsuke-stopped");
            Runtime.getRuntime().addShutdownHook(stopped);
        }
        int status = run(args, new PrintWriter(System.out, true), err);
        try {
            if (stopped != null) Runtime.getRuntime().removeShutdownHook(stopped);
        } catch (IllegalStateException e) {
            // stopped just as it finished: the hook is under way already, and says so
        }
        System.exit(status);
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
            // not the user's mistake: one line, with the trace only when asked for
            line.getErr().println("kitsuke: internal error: " + ex + (Boolean.getBoolean("kitsuke.debug") ? "" : " (run with -Dkitsuke.debug=true for details)"));
            if (Boolean.getBoolean("kitsuke.debug")) ex.printStackTrace(line.getErr());
            return EXIT_INTERNAL_ERROR;
        });
        cl.setParameterExceptionHandler((ex, a) -> {
            // one line, and where to look
            ex.getCommandLine().getErr().println(ex.getMessage() + " (see '" + ex.getCommandLine().getCommandSpec().qualifiedName() + " --help')");
            return EXIT_BAD_INPUT;
        });
        return cl.execute(args);
    }

    /**
     * Opens the window on the default scene, then opens the file named, if any, and waits until it is closed.
     *
     * @return 0 when the window was closed, 1 when there is no display for it
     * @throws BadInputException when the file named does not exist
     * @throws Exception when the window cannot be built
     */
    @Override
    public Integer call() throws Exception {
        // a name that is no file, such as a mistyped command ('rendr'), is told here rather than in a window
        if (file != null && !Files.exists(file)) {
            throw new BadInputException(file.toString(), "no such file, nor a command (see 'kitsuke --help')");
        }
        if (GraphicsEnvironment.isHeadless()) {
            System.err.println("kitsuke: no display for the window (set DISPLAY, or use a command such as 'render')");
            return 1;
        }
        CountDownLatch closed = new CountDownLatch(1);
        List<String> warnings = new ArrayList<>();
        Body body = BodyLoader.loadDefault(warnings);
        DefaultScene scene = DefaultScene.create();
        MainFrame frame = MainFrame.launch(body, "default character", scene.pattern(), scene.bodyStrokes(), warnings);
        Path open = file;
        SwingUtilities.invokeLater(() -> {
            // work an earlier run left unsaved is offered first; the file named is opened unless that is taken
            if (!frame.offerRecovery() && open != null) frame.projects().openFile(open);
        });
        SwingUtilities.invokeLater(() -> frame.addWindowListener(new WindowAdapter() {
            @Override
            public void windowClosed(WindowEvent e) {
                closed.countDown();
            }
        }));
        closed.await();
        return 0;
    }
}
