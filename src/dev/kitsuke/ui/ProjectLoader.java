package dev.kitsuke.ui;

import dev.kitsuke.project.Project;
import dev.kitsuke.project.ProjectBodyLoader;
import dev.kitsuke.project.ProjectReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.ExecutionException;
import java.util.function.Predicate;
import java.util.function.Supplier;
import javax.swing.SwingWorker;

/**
 * Reads a project off the event thread and hands it over to be shown ({@link ProjectActions}): a file
 * opened, a recovery file, or a project made in place (New). A body file that is not where the project
 * says is asked for, and the project read again with it; any other fault is one line in the status bar
 * and a dialog, and nothing changes (but a project file that is gone leaves the recent files).
 */
final class ProjectLoader {
    /** Shows a loaded project. */
    interface Shown {
        /**
         * @param l        the project loaded
         * @param asFile   the project file it becomes, or null for an unsaved project
         * @param readFrom the file it was read from, or null
         * @param dirty    whether it starts with unsaved changes
         */
        void shown(ProjectState.Loaded l, Path asFile, Path readFrom, boolean dirty);
    }

    private final StatusBar status;
    private final Supplier<ProjectDialogs> dialogs;
    private final Shown shown;
    private final Predicate<Path> gone;

    /**
     * @param status  the status bar
     * @param dialogs the dialogs to ask through, as they are at the time (tests put their own in)
     * @param shown   shows what was loaded
     * @param gone    told of a project file that is not there (it leaves the recent files): whether it was listed
     */
    ProjectLoader(StatusBar status, Supplier<ProjectDialogs> dialogs, Shown shown, Predicate<Path> gone) {
        this.status = status;
        this.dialogs = dialogs;
        this.shown = shown;
        this.gone = gone;
    }

    /**
     * Reads a project and shows it, with {@code asFile} as its project file.
     *
     * @param readFrom the file to read (a project, or a recovery file)
     * @param asFile   the project file it becomes, or null for an unsaved project
     * @param bodyFile where its body is instead of where it says, or null
     * @param dirty    whether it starts with unsaved changes
     * @return the loading task, done when the project is shown or the error reported
     */
    SwingWorker<?, ?> load(Path readFrom, Path asFile, Path bodyFile, boolean dirty) {
        SwingWorker<ProjectState.Loaded, Void> w = new SwingWorker<>() {
            @Override
            protected ProjectState.Loaded doInBackground() {
                return ProjectState.load(ProjectReader.read(readFrom), readFrom, bodyFile);
            }

            @Override
            protected void done() {
                try {
                    ProjectState.Loaded l = get();
                    shown.shown(l, asFile, readFrom, dirty || bodyFile != null);
                } catch (ExecutionException e) {
                    failed(readFrom, asFile, dirty, e.getCause());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        w.execute();
        return w;
    }

    /**
     * Loads the body of a project made in place and shows it.
     *
     * @param p        the project
     * @param asFile   the project file it becomes, or null for an unsaved project
     * @param readFrom the file its relative paths are read against, or null
     * @param bodyFile where its body is instead of where it says, or null
     * @param dirty    whether it starts with unsaved changes
     */
    void show(Project p, Path asFile, Path readFrom, Path bodyFile, boolean dirty) {
        new SwingWorker<ProjectState.Loaded, Void>() {
            @Override
            protected ProjectState.Loaded doInBackground() {
                return ProjectState.load(p, readFrom == null ? Path.of("untitled.kitsuke") : readFrom, bodyFile);
            }

            @Override
            protected void done() {
                try {
                    shown.shown(get(), asFile, readFrom, dirty);
                } catch (ExecutionException e) {
                    failed(readFrom, asFile, dirty, e.getCause());
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        }.execute();
    }

    private void failed(Path readFrom, Path asFile, boolean dirty, Throwable cause) {
        if (cause instanceof ProjectBodyLoader.MissingBodyException m && readFrom != null) {
            status.error(m.getMessage());
            Path found = dialogs.get().locateBody(m.expected());
            if (found != null) load(readFrom, asFile, found, dirty);
            return;
        }
        // a project made in place (New) was read from no file: name what it could not load
        String line = FailureLines.reading(readFrom != null ? readFrom.toString() : "the new project", cause);
        if (readFrom != null && Files.notExists(readFrom) && gone.test(readFrom)) line += " (taken off File > Open Recent)";
        status.error(line);
        dialogs.get().error("Cannot open project", line);
    }
}
