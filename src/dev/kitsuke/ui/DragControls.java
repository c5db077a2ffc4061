package dev.kitsuke.ui;

import dev.kitsuke.body.Body;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.drag.DragMode;
import dev.kitsuke.drag.PinMode;
import dev.kitsuke.drag.Pins;
import dev.kitsuke.ui.view3d.DragTool3D;
import dev.kitsuke.ui.view3d.PinLayer;
import dev.kitsuke.ui.view3d.PinTool3D;
import dev.kitsuke.ui.view3d.StrokeTool3D;
import dev.kitsuke.ui.view3d.View3DPanel;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.swing.Action;
import javax.swing.JButton;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JComponent;
import javax.swing.JPopupMenu;
import javax.swing.JToggleButton;
import javax.swing.JToolBar;
import javax.swing.KeyStroke;
import javax.swing.SwingUtilities;

/**
 * The drag and pin tools of the 3D view (PAPER.md Technique 2) and their modes: Drag (the default tool
 * once there is a garment) grabs the cloth and drags it over the body, run off the event thread by a
 * {@link GarmentDrag}; Pin pins and unpins cloth vertices with a click, the pins drawn by a
 * {@link PinLayer}. The drag modes (along the body, along the cloth, vertex, rigid) and naive pins are
 * kept for comparison (Fig. 5, 10, 11). A drag and a pin click are each one undoable edit.
 * Event thread.
 */
final class DragControls {
    /** What the controls need from the pane. */
    interface Host {
        /**
         * @param name   the edit's name
         * @param before a snapshot of the garment before it
         */
        void record(String name, Garment.Snapshot before);

        /** @param q the garment's figures after a drag */
        void measured(ClothQuality q);

        /**
         * @param x pixel x of a click that grabbed nothing (selects a stroke)
         * @param y pixel y
         */
        void clicked(int x, int y);

        /** The garment moved (cloth strokes follow it), before the frame that shows it. */
        void moved();
    }

    private final View3DPanel view;
    private final StatusBar status;
    private final GarmentView shown;
    private final StrokeTools strokes;
    private final Host host;
    private final GarmentDrag worker;
    private final ToggleAction dragTool;
    private final ToggleAction pinTool;
    private final List<ToggleAction> modes;
    private final ToggleAction naivePins;
    private Garment garment;
    private DragTool3D drag;
    private PinTool3D pin;
    private PinLayer pins;
    private Garment.Snapshot before;
    /** Whether the cursor moved since the grab (a press and release in place is a click). */
    private boolean movedSinceGrab;
    /** Whether another tool (bone editing) holds the view. */
    private java.util.function.BooleanSupplier elsewhere = () -> false;

    /**
     * @param view   the 3D view
     * @param status the status bar
     * @param shown  how the garment shows (the drag moves it)
     * @param strokes the stroke tool's toggles (the tools exclude each other)
     * @param host   the pane
     */
    DragControls(View3DPanel view, StatusBar status, GarmentView shown, StrokeTools strokes, Host host) {
        this.view = view;
        this.status = status;
        this.shown = shown;
        this.strokes = strokes;
        this.host = host;
        worker = new GarmentDrag((g, pos) -> shown.moved(g, pos, host::moved));
        dragTool = new ToggleAction("Drag cloth", "<html><b>Drag cloth (D)</b><br>Drag the garment over the body: the whole garment follows along the body"
                + "<br>(Fig. 6), less toward pins. The default tool once there is a garment. Right drag turns the view.</html>", null, this::setDragTool);
        pinTool = new ToggleAction("Pin", "<html><b>Pin (P)</b><br>Click the cloth to pin that point, click a pin to unpin it."
                + "<br>Pins never move and bound what a drag moves (a row of pins keeps the cloth beyond it still).</html>", null, this::setPinTool);
        modes = List.of(
                mode(DragMode.SURFACE, "Drag along the body", "1", "the drag turns to follow the body surface (the paper's drag, Fig. 10 left)"),
                mode(DragMode.CLOTH_SURFACE, "Drag along the cloth", "2", "the drag turns with the cloth's own surface (Fig. 10 right; wrinkles disturb it)"),
                mode(DragMode.VERTEX, "Vertex drag", "3", "only the grabbed point moves; the rest follows by relaxation (Fig. 5)"),
                mode(DragMode.RIGID, "Rigid drag", "4", "the whole garment moves by the drag (Fig. 5)"));
        modes.get(0).putValue(Action.SELECTED_KEY, true);
        naivePins = new ToggleAction("Naive pins", "<html><b>Naive pins (Shift+P)</b><br>Pins only hold their own points (Fig. 11 top, for comparison)."
                + "<br>Off (the default): the drag fades toward the pins (Fig. 11 bottom).</html>", null,
                on -> status.show(on ? "Naive pins: pinned points are only held" : "Pins attenuate the drag around them"));
    }

    private ToggleAction mode(DragMode m, String name, String key, String what) {
        ToggleAction[] self = new ToggleAction[1];
        self[0] = new ToggleAction(name, "<html><b>" + name + " (" + key + ")</b><br>" + what + "</html>", null, on -> {
            // one mode is always on: choosing one turns the others off
            for (ToggleAction a : modes) a.putValue(Action.SELECTED_KEY, a == self[0]);
            status.show(name + ": " + what);
        });
        self[0].putValue("mode", m);
        return self[0];
    }

    /** @param otherTool whether another tool holds the view: then these tools leave it alone */
    void yieldTo(java.util.function.BooleanSupplier otherTool) {
        elsewhere = otherTool;
    }

    /** @return the Drag and Pin toggles */
    List<ToggleAction> tools() {
        return List.of(dragTool, pinTool);
    }

    /** @return the drag mode chosen */
    DragMode mode() {
        for (ToggleAction a : modes) if (a.isOn()) return (DragMode) a.getValue("mode");
        return DragMode.SURFACE;
    }

    /** @return how pins act */
    PinMode pinMode() {
        return naivePins.isOn() ? PinMode.NAIVE : PinMode.ATTENUATED;
    }

    /** @return the actions for the Garment menu, in order (null: a separator) */
    List<Action> menuActions() {
        java.util.ArrayList<Action> out = new java.util.ArrayList<>(List.of(dragTool, pinTool));
        out.add(null);
        out.addAll(modes);
        out.add(naivePins);
        return out;
    }

    /** @param bar gets the Drag and Pin toggles and the modes button */
    void addTo(JToolBar bar) {
        for (Action a : new Action[] {dragTool, pinTool}) {
            JToggleButton b = new JToggleButton(a);
            b.setFocusable(false);
            if (a == dragTool) b.setText("Drag");
            bar.add(b);
        }
        JPopupMenu menu = new JPopupMenu();
        for (ToggleAction a : modes) menu.add(new JCheckBoxMenuItem(a));
        menu.addSeparator();
        menu.add(new JCheckBoxMenuItem(naivePins));
        JButton modesButton = new JButton("\u25be");
        modesButton.setFocusable(false);
        modesButton.setToolTipText("<html><b>Drag mode</b> (1 to 4, Shift+P for naive pins)<br>How a drag moves the garment, and how pins act; for comparison.</html>");
        modesButton.addActionListener(e -> menu.show(modesButton, 0, modesButton.getHeight()));
        bar.add(modesButton);
    }

    /**
     * Binds the keys (D, P, 1 to 4, Shift+P) while the focus is in the pane.
     *
     * @param pane the pane
     */
    void bindKeys(JComponent pane) {
        PaneControls.bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_D, 0), "drag-tool", dragTool);
        PaneControls.bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_P, 0), "pin-tool", pinTool);
        PaneControls.bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_P, InputEvent.SHIFT_DOWN_MASK), "naive-pins", naivePins);
        for (int i = 0; i < modes.size(); i++) PaneControls.bind(pane, KeyStroke.getKeyStroke(KeyEvent.VK_1 + i, 0), "drag-mode-" + i, modes.get(i));
    }

    /**
     * A new body: new tools on it, no garment.
     *
     * @param body the body
     */
    void setBody(Body body) {
        if (pins != null) view.removePainter(pins);
        pins = new PinLayer(body);
        view.addPainter(pins);
        drag = new DragTool3D(body, this::clothNow, new DragTool3D.Listener() {
            @Override
            public void grabbed(int vertex) {
                grab(vertex);
            }

            @Override
            public void moved(float x, float y, float z) {
                if (before == null) return;
                movedSinceGrab = true;
                worker.moveTo(x, y, z);
            }

            @Override
            public void released() {
                release();
            }

            @Override
            public void clicked(int x, int y) {
                host.clicked(x, y);
            }
        });
        pin = new PinTool3D(body, this::clothNow, this::togglePin);
        garment = null;
        releaseTools();
        install();
    }

    /**
     * The garment shown changed (a wrap, an undo, another body): a drag under way is dropped; the drag
     * tool turns on when a garment appears and no other tool is on, and the drag and pin tools come up when
     * it goes.
     *
     * @param g the garment now, or null
     */
    void setGarment(Garment g) {
        if (g != garment) {
            worker.cancel();
            before = null;
            if (garment == null && g != null && !strokes.isOn() && !pinTool.isOn() && !elsewhere.getAsBoolean()) dragTool.putValue(Action.SELECTED_KEY, true);
            if (g == null) releaseTools();
            garment = g;
        }
        refreshPins();
        install();
    }

    /** Without a garment, the drag and pin tools come up: they have nothing to act on. */
    private void releaseTools() {
        dragTool.putValue(Action.SELECTED_KEY, false);
        pinTool.putValue(Action.SELECTED_KEY, false);
    }

    /**
     * The stroke tool was turned on or off: on turns the drag and pin tools off.
     *
     * @param on whether it is on now
     */
    void drawing(boolean on) {
        if (on) {
            dragTool.putValue(Action.SELECTED_KEY, false);
            pinTool.putValue(Action.SELECTED_KEY, false);
        } else {
            install();
        }
    }

    /** @return whether a drag is under way (grabbed and not yet recorded) */
    boolean dragging() {
        return before != null;
    }

    /** @return the pins drawn */
    int pinsShown() {
        return pins == null ? 0 : pins.count();
    }

    /** Ends the drag worker (the window closes). */
    void shutDown() {
        worker.shutDown();
    }

    private void setDragTool(boolean on) {
        if (on) {
            pinTool.putValue(Action.SELECTED_KEY, false);
            strokes.off();
            status.show(garment == null ? "Drag: wrap a garment first" : "Drag the cloth over the body (" + modeName() + "); right drag turns the view");
        }
        install();
    }

    private void setPinTool(boolean on) {
        if (on) {
            dragTool.putValue(Action.SELECTED_KEY, false);
            strokes.off();
            status.show(garment == null ? "Pin: wrap a garment first" : "Click the cloth to pin it, a pin to unpin it");
        } else if (garment != null && !strokes.isOn()) {
            // back to the default tool
            dragTool.putValue(Action.SELECTED_KEY, true);
        }
        install();
    }

    private String modeName() {
        for (ToggleAction a : modes) if (a.isOn()) return String.valueOf(a.getValue(Action.NAME)).toLowerCase(java.util.Locale.ROOT);
        return "";
    }

    /** Puts the active tool on the view (the stroke tool, when on, is the pane's). */
    private void install() {
        if (strokes.isOn() || drag == null || elsewhere.getAsBoolean()) return;
        view.setTool(garment == null ? null : pinTool.isOn() ? pin : dragTool.isOn() ? drag : null);
    }

    private StrokeTool3D.Cloth clothNow() {
        return garment == null ? null : new StrokeTool3D.Cloth(garment.positions(), garment.tri());
    }

    private void grab(int vertex) {
        // the last drag is still catching up with its cursor: this press waits for the next
        if (garment == null || before != null) return;
        before = garment.snapshot();
        movedSinceGrab = false;
        worker.grab(garment, vertex, mode(), pinMode());
        status.show(before.pinned()[vertex] ? "That point is pinned: it does not move (Pin tool: click it to unpin)"
                : "Dragging (" + modeName() + ")\u2026");
    }

    private void release() {
        if (before == null) return;
        if (!movedSinceGrab) {
            // a click on the cloth: no drag, no settling, no undo step
            worker.drop();
            before = null;
            return;
        }
        Garment g = garment;
        Garment.Snapshot from = before;
        worker.release(() -> {
            ClothQuality q = g.measure();
            SwingUtilities.invokeLater(() -> {
                if (g != garment || before != from) return;
                before = null;
                host.record("Drag cloth", from);
                host.measured(q);
                status.show(draggedLine(modeName(), from.quality(), q));
            });
        });
    }

    /** How much more strain than before the drag (beyond the bar) is worth a warning: less is the relaxation's own give. */
    static final double STRETCH_WARNING = 0.05;

    /**
     * What the status bar says after a drag: with a warning when the drag left the cloth stretched past
     * the quality bar (10 %) and by {@value #STRETCH_WARNING} more than before it, or cut through the body
     * where it did not (a fitted garment cannot slide far down a body that holds it at the shoulders: it
     * stretches instead).
     *
     * @param mode   the drag mode's name
     * @param before the garment's figures before the drag
     * @param after  after it
     * @return the line
     */
    static String draggedLine(String mode, ClothQuality before, ClothQuality after) {
        List<String> found = new ArrayList<>();
        double strain = after.edgeStrainMax();
        if (strain > ClothQuality.MAX_EDGE_STRAIN && strain > before.edgeStrainMax() + STRETCH_WARNING) {
            found.add(String.format(Locale.ROOT, "stretched the cloth (strain up to %.0f %%)", 100 * strain));
        }
        int cut = after.crossingEdges() - before.crossingEdges();
        if (cut > 0) found.add("cut " + cut + (cut == 1 ? " more edge" : " more edges") + " into the body");
        // short: the figures beside it take most of the status bar (the strain map shows where)
        return found.isEmpty() ? "Dragged (" + mode + ")" : "The drag " + String.join(" and ", found) + "; Ctrl+Z undoes it";
    }

    private void togglePin(int vertex) {
        if (garment == null || before != null) return;
        Garment.Snapshot from = garment.snapshot();
        boolean[] now = new boolean[1];
        garment.edit((s, relaxer) -> now[0] = s.pinned[vertex] = !s.pinned[vertex], null);
        refreshPins();
        host.record(now[0] ? "Pin" : "Unpin", from);
        int pins = Pins.count(garment.pins());
        status.show((now[0] ? "Pinned" : "Unpinned") + " cloth point " + vertex + " (" + (pins == 1 ? "1 pin" : pins + " pins") + ")");
    }

    /** Shows the garment's pins as they are now (after a pin click, a wrap, an undo). */
    void refreshPins() {
        if (pins == null) return;
        if (garment == null) {
            pins.set(new float[0]);
        } else {
            float[] pos = garment.positions();
            boolean[] pinned = garment.pins();
            float[] at = new float[3 * Pins.count(pinned)];
            for (int v = 0, k = 0; v < pinned.length; v++) {
                if (!pinned[v]) continue;
                System.arraycopy(pos, 3 * v, at, k, 3);
                k += 3;
            }
            pins.set(at);
        }
        view.repaint();
    }
}
