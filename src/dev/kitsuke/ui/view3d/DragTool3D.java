package dev.kitsuke.ui.view3d;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.RayHits;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.render.Camera;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import java.awt.event.MouseEvent;
import java.util.function.Supplier;
import org.joml.Vector3f;

/**
 * The drag gesture of the 3D view (PAPER.md Technique 2): mouse-down on the cloth grabs the cloth vertex
 * under the cursor; each mouse move gives the grabbed vertex a target: where the cursor's ray meets the
 * body, lifted along the body's normal by the height the grabbed vertex had above the body, or, where
 * the ray misses the body or meets it far behind the grabbed point, the point of the ray in the view
 * plane through the grabbed point. The work on the cloth is the {@link Listener}'s. A press and release
 * without a move is a click.
 */
public final class DragTool3D implements View3DTool {
    /** A body hit farther than this behind the view plane of the grab is not where the cloth is going, metres. */
    static final float BEHIND = 0.1f;

    /** What the gesture asks for. */
    public interface Listener {
        /** @param vertex the cloth vertex grabbed (mouse-down) */
        void grabbed(int vertex);

        /**
         * The cursor moved: the grabbed vertex's target, metres.
         *
         * @param x target
         * @param y target
         * @param z target
         */
        void moved(float x, float y, float z);

        /** Mouse-up after a grab. */
        void released();

        /**
         * @param x pixel x of a click (press and release without a move)
         * @param y pixel y
         */
        void clicked(int x, int y);
    }

    private final Body body;
    private final Supplier<StrokeTool3D.Cloth> cloth;
    private final Listener listener;
    private final Vector3f origin = new Vector3f();
    private final Vector3f dir = new Vector3f();
    /** The view direction at the grab (the normal of the view plane). */
    private final Vector3f viewDir = new Vector3f();
    private final Vector3f grabbedAt = new Vector3f();
    private final Vector3f target = new Vector3f();
    private final Vector3f screen = new Vector3f();
    private final RayHits hits = new RayHits();
    private final SurfacePoint sp = new SurfacePoint();
    private float lift;
    private boolean grabbing;
    private boolean moved;
    private int pressX;
    private int pressY;

    /**
     * @param body     the body the cloth slides over
     * @param cloth    the garment now (a copy of its positions), or null when there is none
     * @param listener does the work
     */
    public DragTool3D(Body body, Supplier<StrokeTool3D.Cloth> cloth, Listener listener) {
        this.body = body;
        this.cloth = cloth;
        this.listener = listener;
    }

    /** @return whether a grab is in progress */
    public boolean grabbing() {
        return grabbing;
    }

    @Override
    public void pressed(MouseEvent e, Camera camera) {
        pressX = e.getX();
        pressY = e.getY();
        moved = false;
        grabbing = false;
        StrokeTool3D.Cloth c = cloth.get();
        if (c == null) return;
        camera.ray(e.getX(), e.getY(), origin, dir);
        int v = ClothVertexPick.vertex(c, body, origin.x, origin.y, origin.z, dir.x, dir.y, dir.z);
        if (v < 0) return;
        float[] p = c.pos();
        grabbedAt.set(p[3 * v], p[3 * v + 1], p[3 * v + 2]);
        target.set(grabbedAt);
        viewDir.set(dir);
        body.nearest(grabbedAt.x, grabbedAt.y, grabbedAt.z, sp);
        lift = sp.outside(grabbedAt.x, grabbedAt.y, grabbedAt.z) ? sp.distance : 0;
        grabbing = true;
        listener.grabbed(v);
    }

    @Override
    public void dragged(MouseEvent e, Camera camera) {
        if (Math.abs(e.getX() - pressX) + Math.abs(e.getY() - pressY) >= 3) moved = true;
        if (!grabbing || !moved) return;
        target(e.getX(), e.getY(), camera, target);
        listener.moved(target.x, target.y, target.z);
    }

    @Override
    public void released(MouseEvent e, Camera camera) {
        boolean was = grabbing;
        grabbing = false;
        if (was) listener.released();
        if (!moved) listener.clicked(e.getX(), e.getY());
    }

    /**
     * Where the cursor at a pixel takes the grabbed vertex (after a grab).
     *
     * @param x      pixel x
     * @param y      pixel y
     * @param camera the view's camera
     * @param dest   receives the target, metres
     * @return dest
     */
    public Vector3f target(float x, float y, Camera camera, Vector3f dest) {
        camera.ray(x, y, origin, dir);
        // the view plane through the grabbed point: o + t d with (o + t d - g) . v = 0
        float denom = dir.dot(viewDir);
        float tPlane = denom > 1e-6f ? (grabbedAt.x - origin.x) * viewDir.x + (grabbedAt.y - origin.y) * viewDir.y
                + (grabbedAt.z - origin.z) * viewDir.z : 0;
        tPlane = denom > 1e-6f ? tPlane / denom : 0;
        if (body.raycast(origin.x, origin.y, origin.z, dir.x, dir.y, dir.z, hits) > 0 && hits.t(0) < tPlane + BEHIND) {
            body.nearest(hits.x(0), hits.y(0), hits.z(0), sp);
            return dest.set(sp.x + lift * sp.nx, sp.y + lift * sp.ny, sp.z + lift * sp.nz);
        }
        return dest.set(origin).fma(tPlane, dir);
    }

    @Override
    public void paint(Graphics2D g, Camera camera) {
        if (!grabbing || !moved) return;
        // a ring where the grabbed point is going
        camera.project(target.x, target.y, target.z, screen);
        g.setColor(new Color(0xFFD24A));
        g.setStroke(new BasicStroke(2f));
        g.drawOval(Math.round(screen.x) - 6, Math.round(screen.y) - 6, 12, 12);
    }
}
