package dev.kitsuke.ui;

import dev.kitsuke.body.Body;
import dev.kitsuke.ui.view3d.StrokeLayer;
import dev.kitsuke.ui.view3d.StrokeTool3D;
import dev.kitsuke.ui.view3d.View3DPanel;
import dev.kitsuke.wrap.StrokeRays;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import javax.swing.JOptionPane;

/**
 * The strokes of the 3D view and the edits on them: drawing (with the {@link StrokeTool3D}),
 * selecting by a click near a stroke, deleting, giving a stroke another number, renumbering. Each
 * edit replaces the {@link StrokeSet}, redraws the overlay, says what happened in the status bar and
 * posts an undoable edit (the sets before and after; the set is immutable).
 */
final class StrokeEditing {
    /** How near a click must fall to a stroke's line to select it, pixels. */
    static final float PICK_RADIUS = 6;

    private final View3DPanel view;
    private final StatusBar status;
    private final Supplier<StrokeTool3D.Cloth> cloth;
    private final Runnable changed;
    private final DressingHistory history;
    private StrokeLayer layer;
    private StrokeTool3D tool;

    /**
     * @param view    the 3D view
     * @param status  the status bar
     * @param cloth   the garment now, or null when there is none
     * @param changed run after every change of the strokes or the selection
     * @param history where the edits go
     */
    StrokeEditing(View3DPanel view, StatusBar status, Supplier<StrokeTool3D.Cloth> cloth, Runnable changed, DressingHistory history) {
        this.view = view;
        this.status = status;
        this.cloth = cloth;
        this.changed = changed;
        this.history = history;
    }

    /**
     * Starts over on a body.
     *
     * @param body    the body
     * @param set     its strokes
     * @param laser   laser mode
     * @param drawing whether the stroke tool is active
     */
    void setBody(Body body, StrokeSet set, boolean laser, boolean drawing) {
        if (layer != null) view.removePainter(layer);
        layer = new StrokeLayer(body);
        view.addPainter(layer);
        tool = new StrokeTool3D(body, cloth, this::preview, new StrokeTool3D.Listener() {
            @Override
            public void drawn(float[] front, float[] back, StrokeRays rays, boolean onCloth) {
                addDrawn(front, back, rays, onCloth);
            }

            @Override
            public void clicked(int x, int y) {
                select(x, y);
            }
        });
        tool.setLaser(laser);
        view.setTool(drawing ? tool : null);
        show(set, null);
    }

    /** @return the strokes */
    StrokeSet strokes() {
        return layer == null ? StrokeSet.EMPTY : layer.strokes();
    }

    /** @return whether a stroke is selected */
    boolean hasSelection() {
        return layer != null && layer.selected() >= 0;
    }

    /**
     * Replaces the strokes as an undoable edit (none when they are the same).
     *
     * @param name    what the edit does, for the Edit menu ("Delete stroke")
     * @param set     the new strokes
     * @param message what happened, or null
     */
    void edit(String name, StrokeSet set, String message) {
        StrokeSet before = strokes();
        show(set, message);
        history.strokes(name, before, set, s -> show(s, null));
    }

    /**
     * Shows strokes without an edit (a new body, an undo, cloth strokes following the cloth).
     *
     * @param set     the strokes
     * @param message what happened, or null
     */
    void show(StrokeSet set, String message) {
        StrokeTool3D.Cloth c = cloth.get();
        layer.set(set, c == null ? null : c.pos(), c == null ? null : c.tri());
        showOverlay();
        changed.run();
        if (message != null) status.show(message);
    }

    /** The garment moved (a drag, the relaxation): cloth strokes follow it, and every number goes where its stroke shows now. */
    void clothMoved() {
        StrokeSet set = layer.strokes();
        if (set == null || set.size() == 0) return;
        if (set.count(Surface.CLOTH) > 0) {
            show(set, null);
            return;
        }
        StrokeTool3D.Cloth c = cloth.get();
        layer.clothMoved(c == null ? null : c.pos(), c == null ? null : c.tri());
        view.repaint();
    }

    /**
     * @param on    whether drags draw strokes
     * @param laser whether they draw on the front and the back at once
     */
    void setDrawing(boolean on, boolean laser) {
        view.setTool(on ? tool : null);
        if (on) status.show("Drag on the body to draw a stroke" + (laser ? " on its front and back" : "") + "; right drag turns the view");
    }

    /** @param on laser mode */
    void setLaser(boolean on) {
        if (tool != null) tool.setLaser(on);
    }

    private void showOverlay() {
        if (view.renderer() != null) view.renderer().setOverlay(layer.overlay());
        view.requestFrame();
        view.repaint();
    }

    private void preview(List<float[]> lines) {
        layer.setPreview(lines);
        showOverlay();
    }

    private void addDrawn(float[] front, float[] back, StrokeRays rays, boolean onCloth) {
        String surface = onCloth ? "cloth" : "body";
        if (front.length < 6 || length(front) < MIN_LENGTH) {
            status.error("Stroke too short (under 1 cm on the " + surface + "): drag across the " + surface
                    + (rays.missed() > 0 ? "; this one was mostly off it, and only the parts on it count" : ""));
            return;
        }
        // a drag that left the surface keeps only the parts on it, joined
        String cut = rays.missed() > 0 ? ", cut short where the drag left the " + surface + " (only the parts on it are kept)" : "";
        StrokeSet s = strokes();
        if (onCloth) {
            int k = s.nextNumber(Surface.CLOTH);
            s = s.withClothStroke(front, rays.clothTri(), rays.clothBary());
            edit("Draw cloth stroke", s, "Cloth stroke " + k + " drawn" + cut + ": " + clothHint(s, k));
            return;
        }
        int k = s.nextNumber(Surface.BODY);
        s = s.withBodyStroke(front);
        String what = "Body stroke " + k;
        boolean twice = back != null && back.length >= 6 && length(back) >= MIN_LENGTH;
        if (twice) {
            // first and last hits of the rays: the side of the body facing the view and the other
            what = "Laser strokes " + k + " (the side facing you) and " + s.nextNumber(Surface.BODY) + " (the far side)";
            s = s.withBodyStroke(back);
        }
        edit(twice ? "Draw laser strokes" : "Draw stroke", s, what + " drawn" + cut);
    }

    /** Shortest stroke kept, metres: shorter ones are slips of the mouse, or drags that barely touched the surface. */
    static final double MIN_LENGTH = 0.01;

    private static double length(float[] xyz) {
        double l = 0;
        for (int i = 3; i < xyz.length; i += 3) {
            l += Math.sqrt(Math.pow(xyz[i] - xyz[i - 3], 2) + Math.pow(xyz[i + 1] - xyz[i - 2], 2) + Math.pow(xyz[i + 2] - xyz[i - 1], 2));
        }
        return l;
    }

    /**
     * What to do after drawing cloth stroke k: Wrap again pairs cloth stroke k with body stroke k, and
     * wants as many of each.
     */
    static String clothHint(StrokeSet s, int k) {
        boolean partner = s.strokes().stream().anyMatch(t -> t.surface() == Surface.BODY && t.order() == k);
        int body = s.count(Surface.BODY), cloth = s.count(Surface.CLOTH);
        if (!partner) return "draw body stroke " + k + " to pair with it, then press Wrap again";
        if (body == cloth) return "it pairs with body stroke " + k + "; press Wrap again";
        if (body < cloth) return "it pairs with body stroke " + k + "; draw a body stroke for each cloth stroke, then press Wrap again";
        return "it pairs with body stroke " + k + ", but Wrap again wants as many body strokes as cloth strokes (" + body + " and " + cloth
                + "): delete the body strokes not to pair, or Clear (Shift+Delete) and draw both again";
    }

    /**
     * Selects the stroke nearest a pixel (or none when none is near).
     *
     * @param x pixel x
     * @param y pixel y
     */
    void select(int x, int y) {
        view.camera().update(view.getWidth(), view.getHeight());
        int i = layer.strokeAt(view.camera(), x, y, PICK_RADIUS);
        layer.select(i);
        showOverlay();
        changed.run();
        if (i >= 0) status.show(name(strokes().strokes().get(i)) + " selected: Delete removes it, N gives it another number");
    }

    private static String name(SurfaceStroke s) {
        return (s.surface() == Surface.CLOTH ? "Cloth" : "Body") + " stroke " + s.order();
    }

    /**
     * Closes the gaps in the numbers (Ctrl+R), saying which strokes changed number: a stroke pairs with the
     * pattern's (or cloth's) stroke of its new number, which may not be the one it paired with before.
     */
    void renumber() {
        StrokeSet before = strokes(), after = before.withRenumbered();
        List<int[]> moved = new ArrayList<>();
        for (int i = 0; i < before.size(); i++) {
            SurfaceStroke a = before.strokes().get(i);
            int now = after.strokes().get(i).order();
            if (a.order() != now) moved.add(new int[] {a.surface().ordinal(), a.order(), now});
        }
        if (moved.isEmpty()) {
            status.show("The strokes are numbered without gaps already");
            return;
        }
        moved.sort(java.util.Comparator.<int[]>comparingInt(m -> m[0]).thenComparingInt(m -> m[1]));
        List<String> said = new ArrayList<>();
        for (int[] m : moved) said.add((m[0] == Surface.CLOTH.ordinal() ? "cloth " : "body ") + m[1] + " \u2192 " + m[2]);
        edit("Renumber strokes", after, "Strokes renumbered: " + String.join(", ", said) + " (each pairs with the stroke of its new number)");
    }

    /** Deletes the selected stroke; the others keep their numbers, and the next stroke drawn on its surface takes its number. */
    void deleteSelected() {
        int i = layer.selected();
        if (i < 0) {
            status.error("No stroke selected: click a stroke first");
            return;
        }
        String what = name(strokes().strokes().get(i));
        layer.select(-1);
        edit("Delete stroke", strokes().withRemoved(i), what + " deleted: the next stroke drawn takes its number (Ctrl+R closes the gap instead)");
    }

    /** Asks for a new number for the selected stroke. */
    void askNumber() {
        int i = layer.selected();
        if (i < 0) {
            status.error("No stroke selected: click a stroke first");
            return;
        }
        SurfaceStroke s = strokes().strokes().get(i);
        List<SurfaceStroke> ranked = strokes().sorted(s.surface());
        int n = ranked.size();
        // numbers may have gaps (a stroke deleted): the answer is a place among the strokes, which are numbered
        // without gaps after it; offered is the stroke's own number where that is a place, else its place
        int offered = s.order() >= 1 && s.order() <= n ? s.order() : ranked.indexOf(s) + 1;
        String answer = JOptionPane.showInputDialog(view, "New number for " + name(s).toLowerCase(java.util.Locale.ROOT) + " (1 to " + n
                + "; the " + (s.surface() == Surface.CLOTH ? "cloth" : "body") + " strokes are then numbered 1 to " + n + " in order):", offered);
        if (answer == null) return;
        try {
            edit("Set stroke number", strokes().withNumber(i, Integer.parseInt(answer.trim())), name(s) + " is now number " + answer.trim());
        } catch (IllegalArgumentException e) {
            String why = e instanceof NumberFormatException ? "Stroke number: '" + answer.trim() + "' is not a whole number" : e.getMessage();
            status.error(Character.toUpperCase(why.charAt(0)) + why.substring(1) + " (N again to give another)");
        }
    }

    /** Drops the stroke being drawn and the selection. */
    void escape() {
        if (tool != null) tool.cancel();
        layer.select(-1);
        showOverlay();
        changed.run();
    }
}
