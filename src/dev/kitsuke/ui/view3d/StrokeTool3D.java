package dev.kitsuke.ui.view3d;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.RayHits;
import dev.kitsuke.render.Camera;
import dev.kitsuke.wrap.ClothPicker;
import dev.kitsuke.wrap.StrokeRays;
import java.awt.event.MouseEvent;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.Supplier;
import org.joml.Vector3f;

/**
 * The stroke gesture of the 3D view: a left drag draws a stroke on the surface under the cursor.
 * Each cursor position becomes a ray from the camera (the inverse of its view-projection matrix)
 * cast at the body, or at the garment when the drag starts on the cloth. In laser mode the drag
 * draws two strokes at once, where the rays enter the body and where they leave it (its front and
 * back). Ctrl+drag draws on the body through the cloth. A click without a drag is a click, not a stroke.
 */
public final class StrokeTool3D implements View3DTool {
    /** Smallest distance between two points of a stroke, metres. */
    public static final float SPACING = 0.004f;

    /** What a finished gesture gives. */
    public interface Listener {
        /**
         * @param front #P*3 the stroke on the body's front (or on the cloth); P may be below 2 (too short)
         * @param back  #P*3 the laser stroke on the body's back, or null when not in laser mode
         * @param rays  the rays that made them (cloth triangles and barycentrics when on cloth)
         * @param cloth whether the stroke lies on the cloth
         */
        void drawn(float[] front, float[] back, StrokeRays rays, boolean cloth);

        /**
         * @param x pixel x of a click that drew nothing
         * @param y pixel y
         */
        void clicked(int x, int y);
    }

    /** The garment under the strokes: its positions now and its triangles. */
    public record Cloth(float[] pos, int[] tri) {
    }

    private final Body body;
    private final Supplier<Cloth> cloth;
    private final Consumer<List<float[]>> preview;
    private final Listener listener;
    private final Vector3f origin = new Vector3f();
    private final Vector3f dir = new Vector3f();
    private boolean laser;
    private StrokeRays rays;
    private Cloth onCloth;
    private int pressX;
    private int pressY;
    private boolean dragged;

    /**
     * @param body     the body
     * @param cloth    the garment now (a copy of its positions), or null when there is none
     * @param preview  shown while drawing: the polylines so far
     * @param listener told when the gesture ends
     */
    public StrokeTool3D(Body body, Supplier<Cloth> cloth, Consumer<List<float[]>> preview, Listener listener) {
        this.body = body;
        this.cloth = cloth;
        this.preview = preview;
        this.listener = listener;
    }

    /** @param on laser mode: one drag draws on the front and the back of the body */
    public void setLaser(boolean on) {
        laser = on;
    }

    /** @return whether laser mode is on */
    public boolean laser() {
        return laser;
    }

    @Override
    public void pressed(MouseEvent e, Camera camera) {
        rays = new StrokeRays(body, SPACING);
        pressX = e.getX();
        pressY = e.getY();
        dragged = false;
        onCloth = null;
        Cloth c = laser || e.isControlDown() ? null : cloth.get();
        if (c != null) {
            // the drag draws on the cloth when the cloth is the first thing under the cursor
            camera.ray(e.getX(), e.getY(), origin, dir);
            ClothPicker.Hit h = new ClothPicker.Hit();
            RayHits b = new RayHits();
            boolean clothHit = ClothPicker.pick(c.pos(), c.tri(), origin.x, origin.y, origin.z, dir.x, dir.y, dir.z, h);
            int n = body.raycast(origin.x, origin.y, origin.z, dir.x, dir.y, dir.z, b);
            if (clothHit && (n == 0 || h.t <= b.t(0))) onCloth = c;
        }
        add(e, camera);
    }

    @Override
    public void dragged(MouseEvent e, Camera camera) {
        if (rays == null) return;
        if (Math.abs(e.getX() - pressX) + Math.abs(e.getY() - pressY) >= 3) dragged = true;
        add(e, camera);
        List<float[]> lines = new ArrayList<>();
        lines.add(rays.front());
        if (laser) lines.add(rays.back());
        preview.accept(lines);
    }

    @Override
    public void released(MouseEvent e, Camera camera) {
        if (rays == null) return;
        add(e, camera);
        StrokeRays done = rays;
        rays = null;
        preview.accept(List.of());
        if (!dragged) {
            listener.clicked(e.getX(), e.getY());
            return;
        }
        listener.drawn(done.front(), laser ? done.back() : null, done, onCloth != null);
    }

    /** Drops the stroke being drawn. */
    public void cancel() {
        rays = null;
        preview.accept(List.of());
    }

    private void add(MouseEvent e, Camera camera) {
        camera.ray(e.getX(), e.getY(), origin, dir);
        if (onCloth != null) {
            rays.addClothRay(onCloth.pos(), onCloth.tri(), origin.x, origin.y, origin.z, dir.x, dir.y, dir.z);
        } else {
            rays.addBodyRay(origin.x, origin.y, origin.z, dir.x, dir.y, dir.z);
        }
    }
}
