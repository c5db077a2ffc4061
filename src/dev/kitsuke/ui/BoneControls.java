package dev.kitsuke.ui;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.Bone;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.ui.undo.EditHistory;
import dev.kitsuke.ui.undo.StateEdit;
import dev.kitsuke.ui.view3d.BoneTool3D;
import dev.kitsuke.ui.view3d.View3DPanel;
import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.function.BooleanSupplier;
import java.util.function.Supplier;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.JComponent;
import javax.swing.KeyStroke;

/**
 * Editing the body's bones in the 3D view with a {@link BoneTool3D}: the "Edit bones" toggle (E), the
 * selected bone's radius (+ and -) and deletion (Delete), and "Save bones as sidecar". The bones are
 * the pane's {@link BoneSource}'s, which Wrap uses and a project saves; each edit is one undoable
 * step. Other tools turning on turn this one off. Event thread.
 */
final class BoneControls {
    /** Radius factor of one + or - press. */
    static final float STEP = 1.15f;

    private final View3DPanel view;
    private final StatusBar status;
    private final BoneSource source;
    private final EditHistory history;
    private final Supplier<DressingPane.Scene> scene;
    private final BooleanSupplier bonesShown;
    private final Runnable restoreTools;
    private final BoneTool3D tool;
    private final StrokeTools strokes;
    private final List<ToggleAction> others;
    final ToggleAction edit;
    final Action delete;
    final Action thicker;
    final Action thinner;
    final Action saveSidecar;

    /**
     * @param view         the 3D view
     * @param status       the status bar
     * @param source       the body's bones
     * @param history      the window's edit history
     * @param scene        the body shown and its file
     * @param bonesShown   whether the View menu's Bones toggle is on (bones stay shown after editing)
     * @param strokes      the stroke tool (turned off when this one turns on; turning on turns this one off)
     * @param others       the other tools' toggles (turned off when this one turns on; one turning on turns this one off)
     * @param restoreTools puts the other tools back on the view when this one turns off
     */
    BoneControls(View3DPanel view, StatusBar status, BoneSource source, EditHistory history, Supplier<DressingPane.Scene> scene,
            BooleanSupplier bonesShown, StrokeTools strokes, List<ToggleAction> others, Runnable restoreTools) {
        this.view = view;
        this.status = status;
        this.source = source;
        this.history = history;
        this.scene = scene;
        this.bonesShown = bonesShown;
        this.restoreTools = restoreTools;
        tool = new BoneTool3D(() -> scene.get().body(), () -> bones().bones(), new BoneTool3D.Listener() {
            @Override
            public void placed(Bone b) {
                List<Bone> list = new ArrayList<>(bones().bones());
                list.add(new Bone(freeName(list), b.ax(), b.ay(), b.az(), b.bx(), b.by(), b.bz(), b.radius()));
                commit("Place bone", list, list.size() - 1);
            }

            @Override
            public void moved(int index, Bone after) {
                List<Bone> list = new ArrayList<>(bones().bones());
                list.set(index, after);
                commit("Move bone end", list, index);
            }

            @Override
            public void resize(boolean thicker) {
                BoneControls.this.resize(thicker ? STEP : 1 / STEP);
            }

            @Override
            public void selected(int index) {
                Bone b = bones().bones().get(index);
                status.show(String.format(java.util.Locale.ROOT, "Bone %s: %.0f mm long, radius %.1f mm (+ and - change it, Delete removes it)",
                        b.name(), 1000 * b.length(), 1000 * b.radius()));
                view.repaint();
            }

            @Override
            public void message(String line) {
                status.show(line);
                view.repaint();
            }
        });
        edit = new ToggleAction("Edit bones", "<html><b>Edit bones (E)</b><br>Click the body twice to place a bone between the two points"
                + "<br>(each midway through the body under the cursor); drag a bone's end to move it; click a bone to select it."
                + "<br>+ and - (or the wheel over it) change the selected bone's radius, Delete removes it. Wrap uses the bones; a project saves them.</html>",
                null, this::setEditing);
        delete = PaneControls.action("Delete bone", "<html><b>Delete bone (Delete, while editing bones)</b><br>Remove the selected bone</html>",
                null, this::deleteSelected);
        thicker = PaneControls.action("Thicker bone", "<html><b>Thicker bone (+)</b><br>The selected bone's radius grows by 15%</html>",
                null, () -> resize(STEP));
        thinner = PaneControls.action("Thinner bone", "<html><b>Thinner bone (-)</b><br>The selected bone's radius shrinks by 15%</html>",
                null, () -> resize(1 / STEP));
        saveSidecar = PaneControls.action("Save bones as sidecar", "<html><b>Save bones as sidecar</b><br>Write the body's bones to NAME.bones.json beside its OBJ,"
                + "<br>where the body's bones are read from next time</html>", null, this::saveSidecar);
        List<ToggleAction> all = new ArrayList<>(strokes.toggles());
        all.addAll(others);
        for (ToggleAction o : all) {
            o.addPropertyChangeListener(e -> {
                if (Action.SELECTED_KEY.equals(e.getPropertyName()) && Boolean.TRUE.equals(e.getNewValue()) && edit.isOn()) {
                    edit.putValue(Action.SELECTED_KEY, false);
                    leave();
                }
            });
        }
        this.strokes = strokes;
        this.others = others;
    }

    /** @return whether bone editing is on */
    boolean isOn() {
        return edit.isOn();
    }

    /** @return the tool (for tests) */
    BoneTool3D tool() {
        return tool;
    }

    /**
     * Binds E, + and - while the focus is in the pane, and makes Delete delete the selected bone while
     * editing bones (else what it did before).
     *
     * @param pane the pane
     */
    void bindKeys(JComponent pane) {
        PaneControls.bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_E, 0), "edit-bones", edit);
        for (int k : new int[] {KeyEvent.VK_PLUS, KeyEvent.VK_EQUALS, KeyEvent.VK_ADD}) {
            PaneControls.bind(pane, KeyStroke.getKeyStroke(k, 0), "bone-thicker", thicker);
        }
        PaneControls.bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_PLUS, java.awt.event.InputEvent.SHIFT_DOWN_MASK), "bone-thicker", thicker);
        PaneControls.bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_EQUALS, java.awt.event.InputEvent.SHIFT_DOWN_MASK), "bone-thicker", thicker);
        for (int k : new int[] {KeyEvent.VK_MINUS, KeyEvent.VK_SUBTRACT}) PaneControls.bind(pane, KeyStroke.getKeyStroke(k, 0), "bone-thinner", thinner);
        delete.putValue(dev.kitsuke.ui.editor.PaneKeys.KEY, KeyStroke.getKeyStroke(KeyEvent.VK_DELETE, 0));
        Action before = pane.getActionMap().get("delete");
        pane.getActionMap().put("delete", new AbstractAction("delete") {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                if (edit.isOn()) delete.actionPerformed(e);
                else if (before != null) before.actionPerformed(e);
            }
        });
        Action escape = pane.getActionMap().get("escape");
        pane.getActionMap().put("escape", new AbstractAction("escape") {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                if (edit.isOn() && tool.placing()) {
                    tool.cancel();
                    status.show("Bone dropped");
                    view.repaint();
                } else if (escape != null) {
                    escape.actionPerformed(e);
                }
            }
        });
    }

    /** @return the actions for the Garment menu, in order */
    List<Action> menuActions() {
        return List.of(edit, thicker, thinner, delete, saveSidecar);
    }

    /** @return the bones of the body shown (its sidecar's, else fitted, else none) */
    BoneSet bones() {
        DressingPane.Scene s = scene.get();
        return s.body() == null ? BoneSet.none() : source.bonesFor(s.body(), s.bodyFile());
    }

    private void setEditing(boolean on) {
        if (!on) {
            leave();
            return;
        }
        // the stroke tool turns off as a click would; drag and pin are just unselected
        strokes.off();
        for (ToggleAction o : others) o.putValue(Action.SELECTED_KEY, false);
        tool.cancel();
        tool.select(-1);
        view.setTool(tool);
        refresh();
        status.show(bones().bones().size() + " bones: click the body twice to place one, drag an end to move it, click one to select it");
    }

    private void leave() {
        tool.cancel();
        if (view.tool() == tool) view.setTool(null);
        refresh();
        restoreTools.run();
    }

    /** Shows the bones as they are now while editing or while the Bones toggle is on; else hides them. */
    void refresh() {
        if (view.renderer() != null) {
            boolean show = edit.isOn() || bonesShown.getAsBoolean();
            view.renderer().setBones(show ? capsules(tool.shown()) : null);
            view.requestFrame();
        }
        view.repaint();
    }

    private static float[] capsules(List<Bone> list) {
        float[] c = new float[7 * list.size()];
        for (int i = 0; i < list.size(); i++) {
            Bone b = list.get(i);
            System.arraycopy(new float[] {b.ax(), b.ay(), b.az(), b.bx(), b.by(), b.bz(), b.radius()}, 0, c, 7 * i, 7);
        }
        return c;
    }

    /** Puts new bones for the body shown as one undoable edit, selecting one. */
    private void commit(String name, List<Bone> list, int select) {
        Body b = scene.get().body();
        BoneSet before = bones(), after = new BoneSet(list);
        source.use(b, after);
        tool.select(select);
        history.addEdit(new StateEdit<>(name, before, after, s -> {
            source.use(b, s);
            if (tool.selected() >= s.bones().size()) tool.select(-1);
            refresh();
        }));
        refresh();
        status.show(name + " (" + list.size() + " bones; Wrap uses them)");
    }

    private void deleteSelected() {
        int i = tool.selected();
        List<Bone> list = new ArrayList<>(bones().bones());
        if (i < 0 || i >= list.size()) {
            status.show("Click a bone to select it first");
            return;
        }
        list.remove(i);
        commit("Delete bone", list, -1);
    }

    private void resize(float factor) {
        if (!edit.isOn()) return;
        int i = tool.selected();
        List<Bone> list = new ArrayList<>(bones().bones());
        if (i < 0 || i >= list.size()) {
            status.show("Click a bone to select it first");
            return;
        }
        Bone b = BoneTool3D.resized(list.get(i), factor);
        if (b.radius() == list.get(i).radius()) {
            status.show(String.format(java.util.Locale.ROOT, "Bone %s keeps its radius %.1f mm (the limit)", b.name(), 1000 * b.radius()));
            return;
        }
        list.set(i, b);
        commit(factor > 1 ? "Thicker bone" : "Thinner bone", list, i);
    }

    private static String freeName(List<Bone> list) {
        Set<String> used = new HashSet<>();
        for (Bone b : list) used.add(b.name());
        int n = 1;
        while (used.contains("bone." + n)) n++;
        return "bone." + n;
    }

    /** Writes the bones to {@code NAME.bones.json} beside the body's OBJ. */
    void saveSidecar() {
        Path file = scene.get().bodyFile();
        if (file == null) {
            status.error("The default body has no OBJ to save bones beside: open a body OBJ first");
            return;
        }
        Path sidecar = BoneSet.sidecarFor(file);
        BoneSet set = bones();
        try {
            set.save(sidecar);
            status.show("Saved " + set.bones().size() + " bones to " + sidecar);
        } catch (IOException e) {
            status.error(FailureLines.writing(sidecar, e));
        }
    }
}
