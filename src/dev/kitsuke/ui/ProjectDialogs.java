package dev.kitsuke.ui;

import java.awt.Component;
import java.io.File;
import java.nio.file.Path;
import java.util.Locale;
import java.util.prefs.Preferences;
import javax.swing.JFileChooser;
import javax.swing.JOptionPane;
import javax.swing.filechooser.FileNameExtensionFilter;

/**
 * The questions the File menu's project commands ask: which file, save changes or not, where the body
 * went, recover or not. The window asks through Swing dialogs; tests answer in their place.
 */
interface ProjectDialogs {
    /** An answer to "Save changes?". */
    enum Answer {
        /** Save, then go on. */
        SAVE,
        /** Go on without saving. */
        DISCARD,
        /** Do not go on. */
        CANCEL
    }

    /**
     * @param name the project's name
     * @return whether to save the changes first, drop them, or stop
     */
    Answer askSave(String name);

    /** @return the project file to open, or null when cancelled */
    Path chooseOpen();

    /** @return the pattern file to import (SVG, GarmentCode JSON or project), or null when cancelled */
    Path choosePattern();

    /**
     * @param suggested the file to suggest (its folder and name)
     * @return the file to save to, or null when cancelled
     */
    Path chooseSave(Path suggested);

    /**
     * @param expected where the project says its body file is
     * @return where it is now, or null when the user gives up
     */
    Path locateBody(Path expected);

    /**
     * @param what the lost work, in a few words
     * @return whether to recover it
     */
    boolean offerRecovery(String what);

    /**
     * @param title the dialog's title
     * @param line  what went wrong, one line
     */
    void error(String title, String line);

    /**
     * @param parent the window
     * @param prefs  where the last folder is remembered
     * @return dialogs over the window
     */
    static ProjectDialogs swing(Component parent, Preferences prefs) {
        return new ProjectDialogs() {
            private JFileChooser chooser(String title) {
                JFileChooser c = new JFileChooser(prefs.get("lastFolder", null));
                c.setDialogTitle(title);
                c.setFileFilter(new FileNameExtensionFilter("Kitsuke project (*.kitsuke)", "kitsuke"));
                return c;
            }

            private Path chosen(JFileChooser c, int answer) {
                if (answer != JFileChooser.APPROVE_OPTION) return null;
                prefs.put("lastFolder", c.getCurrentDirectory().toString());
                return c.getSelectedFile().toPath();
            }

            @Override
            public Answer askSave(String name) {
                Object[] options = {"Save", "Don't save", "Cancel"};
                int a = JOptionPane.showOptionDialog(parent, "Save changes to " + name + "?", "Save changes?", JOptionPane.YES_NO_CANCEL_OPTION,
                        JOptionPane.WARNING_MESSAGE, null, options, options[0]);
                return a == 0 ? Answer.SAVE : a == 1 ? Answer.DISCARD : Answer.CANCEL;
            }

            @Override
            public Path chooseOpen() {
                JFileChooser c = chooser("Open project");
                return chosen(c, c.showOpenDialog(parent));
            }

            @Override
            public Path choosePattern() {
                JFileChooser c = chooser("Import pattern");
                c.setFileFilter(new FileNameExtensionFilter("Sewing pattern (*.svg, GarmentCode *.json, *.kitsuke)", "svg", "json", "kitsuke"));
                return chosen(c, c.showOpenDialog(parent));
            }

            @Override
            public Path chooseSave(Path suggested) {
                JFileChooser c = chooser("Save project");
                if (suggested != null) c.setSelectedFile(suggested.toFile());
                return chosen(c, c.showSaveDialog(parent));
            }

            @Override
            public Path locateBody(Path expected) {
                JOptionPane.showMessageDialog(parent, "The project's body file is not where it was:\n" + expected + "\nShow where it is now.",
                        "Body file not found", JOptionPane.WARNING_MESSAGE);
                JFileChooser c = new JFileChooser(existingParent(expected));
                c.setDialogTitle("Where is " + expected.getFileName() + "?");
                c.setFileFilter(new FileNameExtensionFilter("Wavefront OBJ (*.obj)", "obj"));
                c.setSelectedFile(new File(expected.getFileName().toString()));
                return c.showOpenDialog(parent) == JFileChooser.APPROVE_OPTION ? c.getSelectedFile().toPath() : null;
            }

            @Override
            public boolean offerRecovery(String what) {
                return JOptionPane.showConfirmDialog(parent, "Kitsuke found work that was not saved: " + what + ".\nRecover it?",
                        "Recover unsaved work", JOptionPane.YES_NO_OPTION, JOptionPane.QUESTION_MESSAGE) == JOptionPane.YES_OPTION;
            }

            @Override
            public void error(String title, String line) {
                JOptionPane.showMessageDialog(parent, line, title, JOptionPane.ERROR_MESSAGE);
            }
        };
    }

    /** The nearest folder of a path that exists, for a file chooser to start in. */
    private static File existingParent(Path p) {
        Path d = p.toAbsolutePath().getParent();
        while (d != null && !d.toFile().isDirectory()) d = d.getParent();
        return d == null ? null : d.toFile();
    }

    /**
     * @param f a file chosen to save to
     * @return it, with {@code .kitsuke} added when its name lacks it
     */
    static Path withExtension(Path f) {
        String n = f.getFileName().toString();
        return n.toLowerCase(Locale.ROOT).endsWith(".kitsuke") ? f : f.resolveSibling(n + ".kitsuke");
    }
}
