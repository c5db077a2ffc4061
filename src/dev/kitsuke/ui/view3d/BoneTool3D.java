package dev.kitsuke.ui.view3d;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.Bone;
import dev.kitsuke.body.RayHits;
import dev.kitsuke.render.Camera;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.event.MouseEvent;
import java.awt.event.MouseWheelEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Supplier;
import org.joml.Vector3f;

/**
 * The bone editing gesture of the 3D view. A point is the midpoint of the pick ray's first and last
 * body hits, so it lies inside the limb under the cursor. Two clicks on the body place a bone between
 * their points; a press near a bone's end drags that end (it follows the point under the cursor); a
 * click near a bone selects it. The listener turns each finished gesture into an edit.
 */
public final class BoneTool3D implements View3DTool {
    /** Pixels within which a press grabs a bone's end or a click selects a bone. */
    public static final int REACH = 10;
    /** Smallest and largest bone radius, metres. */
    public static final float MIN_RADIUS = 0.003f, MAX_RADIUS = 0.3f;

    /** What a finished gesture gives. */
    public interface Listener {
        /**
         * @param bone the bone placed by two clicks
         */
        void placed(Bone bone);

        /**
         * @param index the bone whose end was dragged
         * @param after the bone with its end moved
         */
        void moved(int index, Bone after);

        /** @param thicker whether the wheel over the selected bone asks for a thicker one (else thinner) */
        void resize(boolean thicker);

        /** @param index the bone selected by a click, or -1 */
        void selected(int index);

        /** @param line what happened, for the status bar */
        void message(String line);
    }

    private static final Color BONE = new Color(0x8FD0FF), SELECTED = new Color(0xFFC83C), PENDING = new Color(0xFF6A3C);
    private static final BasicStroke LINE = new BasicStroke(2f);

    private final Supplier<Body> body;
    private final Supplier<List<Bone>> bones;
    private final Listener listener;
    private final Vector3f origin = new Vector3f();
    private final Vector3f dir = new Vector3f();
    private final Vector3f at = new Vector3f();
    private final Vector3f sa = new Vector3f();
    private final Vector3f sb = new Vector3f();
    private final RayHits hits = new RayHits();
    private int selected = -1;
    /** The first end placed, and half the body's thickness there; null before the first click. */
    private float[] first;
    private int dragBone = -1;
    private boolean dragEndB;
    private Bone dragged;
    private int pressX;
    private int pressY;
    private boolean moved;

    /**
     * @param body     the body now
     * @param bones    the bones now
     * @param listener told the finished gestures
     */
    public BoneTool3D(Supplier<Body> body, Supplier<List<Bone>> bones, Listener listener) {
        this.body = body;
        this.bones = bones;
        this.listener = listener;
    }

    /**
     * The point inside the body under a ray: the midpoint of its first and last body hits.
     *
     * @param body the body
     * @param o    the ray's origin
     * @param d    its direction
     * @param hits scratch hits
     * @param dest receives the midpoint
     * @return half the distance between the two hits (the body's half thickness there), or -1 when
     *         the ray does not cross the body (fewer than two hits; dest unchanged)
     */
    public static float midpoint(Body body, Vector3f o, Vector3f d, RayHits hits, Vector3f dest) {
        int n = body.raycast(o.x, o.y, o.z, d.x, d.y, d.z, hits);
        if (n < 2) return -1;
        int l = n - 1;
        dest.set((hits.x(0) + hits.x(l)) / 2, (hits.y(0) + hits.y(l)) / 2, (hits.z(0) + hits.z(l)) / 2);
        return dest.distance(hits.x(0), hits.y(0), hits.z(0));
    }

    /**
     * @param b    a bone
     * @param endB whether end b moves (else end a)
     * @param p    the end's new place
     * @return the bone with that end at p
     */
    public static Bone withEnd(Bone b, boolean endB, Vector3f p) {
        return endB ? new Bone(b.name(), b.ax(), b.ay(), b.az(), p.x, p.y, p.z, b.radius())
                : new Bone(b.name(), p.x, p.y, p.z, b.bx(), b.by(), b.bz(), b.radius());
    }

    /**
     * @param b      a bone
     * @param factor how much thicker (below 1: thinner)
     * @return the bone with its radius scaled, kept within [{@value #MIN_RADIUS}, {@value #MAX_RADIUS}] m
     */
    public static Bone resized(Bone b, float factor) {
        float r = b.radius() * factor;
        r = Float.isFinite(r) ? Math.max(MIN_RADIUS, Math.min(MAX_RADIUS, r)) : b.radius();
        return new Bone(b.name(), b.ax(), b.ay(), b.az(), b.bx(), b.by(), b.bz(), r);
    }

    /** @return the selected bone's index, or -1 */
    public int selected() {
        return selected;
    }

    /** @param index the bone to select, or -1 */
    public void select(int index) {
        selected = index;
    }

    /** @return the bones as shown: with the end being dragged where it is now */
    public List<Bone> shown() {
        List<Bone> list = new ArrayList<>(bones.get());
        if (dragged != null && dragBone < list.size()) list.set(dragBone, dragged);
        return list;
    }

    /** @return whether the first end of a new bone is placed and the second awaited */
    public boolean placing() {
        return first != null;
    }

    /** Drops a half-placed bone and a drag under way. */
    public void cancel() {
        first = null;
        dragBone = -1;
        dragged = null;
    }

    @Override
    public void pressed(MouseEvent e, Camera camera) {
        pressX = e.getX();
        pressY = e.getY();
        moved = false;
        dragged = null;
        dragBone = -1;
        List<Bone> list = bones.get();
        float best = REACH * REACH;
        for (int i = 0; i < list.size(); i++) {
            Bone b = list.get(i);
            for (int end = 0; end < 2; end++) {
                camera.project(end == 0 ? b.ax() : b.bx(), end == 0 ? b.ay() : b.by(), end == 0 ? b.az() : b.bz(), at);
                float dx = at.x - pressX, dy = at.y - pressY, d2 = dx * dx + dy * dy;
                if (at.z < 0 || at.z > 1 || d2 > best) continue;
                best = d2;
                dragBone = i;
                dragEndB = end == 1;
            }
        }
    }

    @Override
    public void dragged(MouseEvent e, Camera camera) {
        if (Math.abs(e.getX() - pressX) + Math.abs(e.getY() - pressY) >= 3) moved = true;
        if (!moved || dragBone < 0 || dragBone >= bones.get().size()) return;
        camera.ray(e.getX(), e.getY(), origin, dir);
        if (midpoint(body.get(), origin, dir, hits, at) < 0) return;
        dragged = withEnd(bones.get().get(dragBone), dragEndB, at);
        selected = dragBone;
    }

    @Override
    public void released(MouseEvent e, Camera camera) {
        if (moved) {
            if (dragged != null) listener.moved(dragBone, dragged);
            dragged = null;
            dragBone = -1;
            return;
        }
        dragBone = -1;
        click(e.getX(), e.getY(), camera);
    }

    /** The wheel over the selected bone changes its radius (up: thicker); elsewhere the view zooms. */
    @Override
    public boolean wheel(MouseWheelEvent e, Camera camera) {
        if (selected < 0 || e.getPreciseWheelRotation() == 0 || nearest(e.getX(), e.getY(), camera) != selected) return false;
        listener.resize(e.getPreciseWheelRotation() < 0);
        return true;
    }

    private void click(int x, int y, Camera camera) {
        if (first == null) {
            int near = nearest(x, y, camera);
            if (near >= 0) {
                selected = near;
                listener.selected(near);
                return;
            }
        }
        camera.ray(x, y, origin, dir);
        float half = midpoint(body.get(), origin, dir, hits, at);
        if (half < 0) {
            first = null;
            listener.message("Click on the body: a bone end goes midway through it");
            return;
        }
        if (first == null) {
            first = new float[] {at.x, at.y, at.z, half};
            listener.message("First end placed; click where the other end goes (Esc drops it)");
            return;
        }
        // thin enough to stay inside the body at both ends
        float r = Math.max(MIN_RADIUS, Math.min(MAX_RADIUS, 0.5f * Math.min(first[3], half)));
        Bone b = new Bone("bone", first[0], first[1], first[2], at.x, at.y, at.z, r);
        first = null;
        listener.placed(b);
    }

    /** The bone whose screen segment passes within {@link #REACH} pixels of (x, y), or -1. */
    private int nearest(int x, int y, Camera camera) {
        List<Bone> list = bones.get();
        int found = -1;
        float best = REACH;
        for (int i = 0; i < list.size(); i++) {
            Bone b = list.get(i);
            camera.project(b.ax(), b.ay(), b.az(), sa);
            camera.project(b.bx(), b.by(), b.bz(), sb);
            float dx = sb.x - sa.x, dy = sb.y - sa.y, len2 = dx * dx + dy * dy;
            float t = len2 > 0 ? Math.max(0, Math.min(1, ((x - sa.x) * dx + (y - sa.y) * dy) / len2)) : 0;
            float d = (float) Math.hypot(sa.x + t * dx - x, sa.y + t * dy - y);
            if (d < best) {
                best = d;
                found = i;
            }
        }
        return found;
    }

    @Override
    public void paint(Graphics2D g, Camera camera) {
        List<Bone> list = shown();
        g.setStroke(LINE);
        for (int i = 0; i < list.size(); i++) {
            Bone b = list.get(i);
            camera.project(b.ax(), b.ay(), b.az(), sa);
            camera.project(b.bx(), b.by(), b.bz(), sb);
            g.setColor(i == selected ? SELECTED : BONE);
            g.drawLine(Math.round(sa.x), Math.round(sa.y), Math.round(sb.x), Math.round(sb.y));
            g.fillOval(Math.round(sa.x) - 4, Math.round(sa.y) - 4, 8, 8);
            g.fillOval(Math.round(sb.x) - 4, Math.round(sb.y) - 4, 8, 8);
        }
        if (first != null) {
            camera.project(first[0], first[1], first[2], sa);
            g.setColor(PENDING);
            g.drawOval(Math.round(sa.x) - 6, Math.round(sa.y) - 6, 12, 12);
        }
    }
}
