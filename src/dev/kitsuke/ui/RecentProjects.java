package dev.kitsuke.ui;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.prefs.Preferences;
import javax.swing.JMenu;
import javax.swing.JMenuItem;

/**
 * File > Open Recent: the last {@value #COUNT} projects opened or saved, remembered in the user's preferences; one
 * found gone when opened leaves the list.
 */
final class RecentProjects {
    /** How many recent projects the menu lists. */
    static final int COUNT = 8;

    private final JMenu menu = new JMenu("Open Recent");
    private final Consumer<Path> open;
    private Preferences prefs;

    /**
     * @param prefs where the list is kept ({@code recent0}, {@code recent1}, ...)
     * @param open  told the file the user picks
     */
    RecentProjects(Preferences prefs, Consumer<Path> open) {
        this.prefs = prefs;
        this.open = open;
        rebuild();
    }

    /** @param p keep the list here from now on */
    void use(Preferences p) {
        prefs = p;
        rebuild();
    }

    /** @return the menu */
    JMenu menu() {
        return menu;
    }

    /** @return the recent projects, newest first */
    List<Path> files() {
        List<Path> out = new ArrayList<>();
        for (int i = 0; i < COUNT; i++) {
            String s = prefs.get("recent" + i, null);
            if (s != null) out.add(Path.of(s));
        }
        return out;
    }

    /** @param f a project just opened or saved: it goes to the top */
    void remember(Path f) {
        List<Path> list = new ArrayList<>(files());
        list.remove(f);
        list.add(0, f);
        store(list);
    }

    /**
     * @param f a project that is gone (opening it found no such file): it leaves the list
     * @return whether it was on the list
     */
    boolean forget(Path f) {
        List<Path> list = new ArrayList<>(files());
        if (!list.remove(f)) return false;
        store(list);
        return true;
    }

    private void store(List<Path> list) {
        for (int i = 0; i < COUNT; i++) {
            if (i < list.size()) prefs.put("recent" + i, list.get(i).toString());
            else prefs.remove("recent" + i);
        }
        rebuild();
    }

    private void rebuild() {
        menu.removeAll();
        List<Path> list = files();
        for (int i = 0; i < list.size(); i++) {
            Path f = list.get(i);
            JMenuItem item = new JMenuItem((i + 1) + "  " + f.getFileName() + "  \u2014  " + f.getParent());
            item.addActionListener(e -> open.accept(f));
            menu.add(item);
        }
        menu.setEnabled(!list.isEmpty());
    }
}
