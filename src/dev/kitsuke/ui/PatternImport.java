package dev.kitsuke.ui;

import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.io.PatternFiles;
import dev.kitsuke.project.Project;
import dev.kitsuke.wrap.StrokeSet;
import java.io.IOException;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.function.BiConsumer;
import java.util.function.Consumer;
import javax.swing.SwingWorker;

/**
 * File &gt; Import pattern: a new project on the body shown, with its settings, bones and view, and the
 * pattern of a sewing pattern file (FreeSewing SVG, GarmentCode JSON, or another project's) in place of
 * the current one. The garment and the strokes on the body do not come along: they belong to the old
 * pattern. Strokes the file draws on the pattern (a project's) do.
 */
final class PatternImport {
    private PatternImport() {
    }

    /** The window's project as it is now, with body paths relative to a file. */
    interface Gatherer {
        /**
         * @param target the file body paths are relative to
         * @return the project
         * @throws IOException when the body file cannot be read
         */
        Project gather(Path target) throws IOException;
    }

    /**
     * Reads the file and loads the new project in the background.
     *
     * @param status    where "Importing…" shows meanwhile
     * @param f         the pattern file
     * @param directory where the new, unsaved project would be (its body path is relative to it)
     * @param gatherer  the project as the window holds it (its body, bones, view and settings are kept)
     * @param shown     on the event thread: the project to show and the status line that tells what came in
     * @param failed    on the event thread: the one line that says why the file cannot be imported
     * @return the task, or null when the window's body file cannot be read (failed has been told)
     */
    static SwingWorker<ProjectState.Loaded, Void> start(StatusBar status, Path f, Path directory, Gatherer gatherer,
                                                       BiConsumer<ProjectState.Loaded, String> shown, Consumer<String> failed) {
        status.show("Importing " + f.getFileName() + "\u2026");
        Path untitled = directory.resolve("untitled" + Project.EXTENSION).toAbsolutePath();
        Project now;
        try {
            now = gatherer.gather(untitled);
        } catch (IOException e) {
            failed.accept("Cannot import " + f.getFileName() + ": " + FailureLines.reading(FailureLines.fileOf(e, "the body file"), e));
            return null;
        }
        SwingWorker<ProjectState.Loaded, Void> w = new SwingWorker<>() {
            @Override
            protected ProjectState.Loaded doInBackground() {
                Pattern pattern = PatternFiles.readImported(f, true).pattern();
                Project p = new Project(now.body(), pattern, StrokeSet.ofBody(List.of()), now.bones(), null, now.camera(), now.settings());
                return ProjectState.load(p, untitled, null);
            }

            @Override
            protected void done() {
                try {
                    ProjectState.Loaded l = get();
                    shown.accept(l, importedLine(f, l.project().pattern()));
                } catch (ExecutionException e) {
                    failed.accept(FailureLines.reading(f.toString(), e.getCause()));
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
            }
        };
        w.execute();
        return w;
    }

    /**
     * @param f the file imported
     * @param p its pattern
     * @return what came in, and what is left to do before Wrap
     */
    static String importedLine(Path f, Pattern p) {
        int n = p.pieces().size(), seams = p.seams().size();
        String pieces = n + (n == 1 ? " piece, " : " pieces, ");
        // a FreeSewing SVG holds no seams: without them each piece would dress on its own
        String sewn = seams == 0 ? "no seams: sew them (W), then" : seams + (seams == 1 ? " seam:" : " seams:");
        int k = p.strokes().size();
        String strokes = k == 0 ? " draw strokes (K) on the pattern and the body"
                : " draw the partners of its " + k + (k == 1 ? " pattern stroke" : " pattern strokes") + " on the body (K)";
        return "Imported " + f.getFileName() + ": " + pieces + sewn + strokes;
    }
}
