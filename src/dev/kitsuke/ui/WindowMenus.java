package dev.kitsuke.ui;

import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.ui.editor.PaneKeys;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.io.File;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import javax.swing.Action;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JFileChooser;
import javax.swing.JMenu;
import javax.swing.JMenuBar;
import javax.swing.JMenuItem;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;
import javax.swing.filechooser.FileNameExtensionFilter;

/**
 * The window's own commands (open a body and save the 3D view, each asking for its file; quit; the views;
 * wireframe and bones) and the menu bar and tool bar that hold them with the panes' and the projects' commands.
 */
final class WindowMenus {
    private final MainFrame frame;
    /** Where the last file was chosen: the next dialog opens there. */
    private File lastDirectory;
    private final Action openBody;
    private final Action saveView;
    private final Action quit;
    private final Action front;
    private final Action back;
    private final Action side;
    private final Action reset;
    /** View &gt; Wireframe: the edges of the body and the cloth. */
    final ToggleAction wireframe;
    /** View &gt; Bones: the capsule bones inside the body. */
    final ToggleAction bones;

    /** @param frame the window the actions act on */
    WindowMenus(MainFrame frame) {
        this.frame = frame;
        int ctrl = InputEvent.CTRL_DOWN_MASK;
        openBody = PaneControls.action("Open body OBJ\u2026", "Load a character's body from a Wavefront OBJ file (metres)",
                KeyStroke.getKeyStroke(KeyEvent.VK_O, ctrl), this::chooseBody);
        saveView = PaneControls.action("Save 3D view as PNG\u2026", "Write the 3D view, as shown, to a PNG file",
                KeyStroke.getKeyStroke(KeyEvent.VK_P, ctrl | InputEvent.SHIFT_DOWN_MASK), this::chooseViewPng);
        quit = PaneControls.action("Quit", "Close Kitsuke", KeyStroke.getKeyStroke(KeyEvent.VK_Q, ctrl), () -> frame.projects().closeWindow());
        front = viewAction(frame, "Front", ViewPreset.FRONT, KeyEvent.VK_1);
        back = viewAction(frame, "Back", ViewPreset.BACK, KeyEvent.VK_2);
        side = viewAction(frame, "Side", ViewPreset.SIDE, KeyEvent.VK_3);
        reset = PaneControls.action("Reset view", "Front view, whole body in view", KeyStroke.getKeyStroke(KeyEvent.VK_0, ctrl),
                () -> frame.view3d().resetView());
        wireframe = new ToggleAction("Wireframe", "<html><b>Wireframe (Ctrl+W)</b><br>Draw the edges of the body and the cloth</html>",
                KeyStroke.getKeyStroke(KeyEvent.VK_W, ctrl), frame::setWireframe);
        bones = new ToggleAction("Bones", "<html><b>Bones (Ctrl+B)</b><br>Show the capsule bones that keep cloth out of thin body parts</html>",
                KeyStroke.getKeyStroke(KeyEvent.VK_B, ctrl), frame::setBonesShown);
    }

    /** Asks for a PNG and saves the 3D view to it (File &gt; Save 3D view as PNG). */
    private void chooseViewPng() {
        JFileChooser chooser = new JFileChooser(lastDirectory);
        chooser.setDialogTitle("Save 3D view as PNG");
        chooser.setFileFilter(new FileNameExtensionFilter("PNG image (*.png)", "png"));
        chooser.setSelectedFile(new File("kitsuke-view.png"));
        if (chooser.showSaveDialog(frame) != JFileChooser.APPROVE_OPTION) return;
        lastDirectory = chooser.getCurrentDirectory();
        Path file = chooser.getSelectedFile().toPath();
        if (!file.getFileName().toString().toLowerCase(Locale.ROOT).endsWith(".png")) file = file.resolveSibling(file.getFileName() + ".png");
        frame.saveViewPng(file);
    }

    /** Asks for an OBJ and opens it as the body (File &gt; Open body OBJ). */
    private void chooseBody() {
        JFileChooser chooser = new JFileChooser(lastDirectory);
        chooser.setDialogTitle("Open body OBJ");
        chooser.setFileFilter(new FileNameExtensionFilter("Wavefront OBJ (*.obj)", "obj"));
        if (chooser.showOpenDialog(frame) != JFileChooser.APPROVE_OPTION) return;
        lastDirectory = chooser.getCurrentDirectory();
        frame.openBody(chooser.getSelectedFile().toPath());
    }

    private static Action viewAction(MainFrame frame, String name, ViewPreset preset, int key) {
        return PaneControls.action(name, "Look from the " + name.toLowerCase(Locale.ROOT) + ", whole body in view",
                KeyStroke.getKeyStroke(key, InputEvent.CTRL_DOWN_MASK), () -> frame.view3d().setView(preset));
    }

    /**
     * @param projects the project commands of the File menu, in order (null: a separator)
     * @param exports  File &gt; Export
     * @param edit     the editor's Edit menu
     * @param garment  the Garment menu's actions, in order (null: a separator)
     * @return the menu bar: File, Edit, View, Garment
     */
    JMenuBar menuBar(List<JMenuItem> projects, JMenu exports, JMenu edit, List<Action> garment) {
        JMenuBar bar = new JMenuBar();
        JMenu file = new JMenu("File");
        file.setMnemonic(KeyEvent.VK_F);
        for (JMenuItem item : projects) {
            if (item == null) file.addSeparator();
            else file.add(item);
        }
        file.add(openBody);
        file.add(saveView);
        file.add(exports);
        file.addSeparator();
        file.add(quit);
        JMenu view = new JMenu("View");
        view.setMnemonic(KeyEvent.VK_V);
        view.add(front);
        view.add(back);
        view.add(side);
        view.addSeparator();
        view.add(reset);
        view.addSeparator();
        view.add(new JCheckBoxMenuItem(wireframe));
        view.add(new JCheckBoxMenuItem(bones));
        JMenu g = new JMenu("Garment");
        g.setMnemonic(KeyEvent.VK_G);
        for (Action a : garment) {
            if (a == null) g.addSeparator();
            else g.add(PaneKeys.item(a));
        }
        bar.add(file);
        bar.add(edit);
        bar.add(view);
        bar.add(g);
        return bar;
    }

    /** @return the tool bar above both panes: open a body, then the views */
    JToolBar toolBar() {
        JToolBar bar = new JToolBar();
        bar.setFloatable(false);
        bar.add(openBody);
        bar.addSeparator();
        bar.add(front);
        bar.add(back);
        bar.add(side);
        bar.add(reset);
        return bar;
    }
}
