package dev.kitsuke.render;

import org.joml.Matrix4f;
import org.joml.Matrix4fc;
import org.joml.Quaternionf;
import org.joml.Vector3f;

/**
 * A perspective camera orbiting a target: virtual-trackball rotation, pan, zoom, reset and the
 * front/back/side presets. A preset frames the scene's bounding box so that all of it fits the
 * viewport with a small margin; the framing follows the viewport's shape until the user rotates,
 * pans or zooms.
 * <p>
 * Not thread-safe: one thread changes it (the UI thread), and a copy ({@link #set}) goes to the
 * renderer for each frame. Matrices are reused fields: {@link #update} recomputes them.
 */
public final class Camera {
    private static final float FOV_Y = (float) Math.toRadians(30);
    private static final float MARGIN = 0.92f;

    private final Vector3f center = new Vector3f(0, 1, 0);
    private final Vector3f halfSize = new Vector3f(0.5f);
    private float radius = 1f;
    private final Vector3f target = new Vector3f(0, 1, 0);
    private final Quaternionf orientation = new Quaternionf();
    private float distance = 4f;
    private boolean fitted = true;
    private int width = 1;
    private int height = 1;

    private final Matrix4f view = new Matrix4f();
    private final Matrix4f projection = new Matrix4f();
    private final Matrix4f viewProjection = new Matrix4f();
    private final Vector3f from = new Vector3f();
    private final Vector3f to = new Vector3f();
    private final Quaternionf turn = new Quaternionf();
    private final int[] viewport = new int[4];

    /**
     * Sets the scene to frame and resets the view to the front preset.
     *
     * @param bounds 6 floats: min xyz, max xyz (as {@code TriMesh.bounds} gives); must be finite
     */
    public void frame(float[] bounds) {
        center.set((bounds[0] + bounds[3]) / 2, (bounds[1] + bounds[4]) / 2, (bounds[2] + bounds[5]) / 2);
        halfSize.set(bounds[3] - bounds[0], bounds[4] - bounds[1], bounds[5] - bounds[2]).mul(0.5f);
        radius = Math.max(1e-3f, halfSize.length());
        reset();
    }

    /** Front preset, the whole scene in view, no pan. */
    public void reset() {
        preset(ViewPreset.FRONT);
    }

    /**
     * Looks at the scene from one side, framing all of it.
     *
     * @param preset the side
     */
    public void preset(ViewPreset preset) {
        orientation.rotationY(preset.yaw);
        target.set(center);
        fitted = true;
    }

    /**
     * Rotates by a drag of the virtual trackball from one pixel to another (y down, as on screen).
     *
     * @param x0 start x, pixels
     * @param y0 start y
     * @param x1 end x
     * @param y1 end y
     */
    public void rotate(float x0, float y0, float x1, float y1) {
        trackballPoint(x0, y0, from);
        trackballPoint(x1, y1, to);
        // the scene turns with the cursor: a rotation in view space applied after the current one
        orientation.premul(turn.rotationTo(from, to)).normalize();
        fitted = false;
    }

    /**
     * Moves the scene with the cursor in the view plane.
     *
     * @param dx cursor motion in x, pixels
     * @param dy cursor motion in y, pixels (down positive)
     */
    public void pan(float dx, float dy) {
        float perPixel = 2f * distance * (float) Math.tan(FOV_Y / 2) / height;
        fitted = false;
        // the view's right and up axes in world space are the inverse rotation's images of x and y
        Vector3f right = orientation.positiveX(from);
        Vector3f up = orientation.positiveY(to);
        target.fma(-dx * perPixel, right).fma(dy * perPixel, up);
    }

    /**
     * Zooms in (positive) or out (negative) by wheel steps, each 10%.
     *
     * @param steps wheel steps; positive brings the scene closer
     */
    public void zoom(float steps) {
        distance = Math.max(0.02f * radius, Math.min(40f * radius, distance * (float) Math.pow(1.1, -steps)));
        fitted = false;
    }

    /**
     * Sets the viewport size and recomputes the matrices.
     *
     * @param width  pixels, at least 1
     * @param height pixels, at least 1
     * @return this
     */
    public Camera update(int width, int height) {
        this.width = Math.max(1, width);
        this.height = Math.max(1, height);
        if (fitted) distance = fitDistance();
        float d = distance;
        float near = Math.max(d - 3 * radius, d * 0.02f);
        projection.setPerspective(FOV_Y, (float) this.width / this.height, near, d + 3 * radius);
        view.translation(0, 0, -d).rotate(orientation).translate(-target.x, -target.y, -target.z);
        projection.mul(view, viewProjection);
        viewport[2] = this.width;
        viewport[3] = this.height;
        return this;
    }

    /** @return world to view (rigid), as of the last {@link #update} */
    public Matrix4fc view() {
        return view;
    }

    /** @return view to clip, as of the last {@link #update} */
    public Matrix4fc projection() {
        return projection;
    }

    /** @return the viewport width of the last {@link #update} */
    public int width() {
        return width;
    }

    /** @return the viewport height of the last {@link #update} */
    public int height() {
        return height;
    }

    /**
     * The ray through a pixel, for picking (after {@link #update}).
     *
     * @param x          pixel x
     * @param y          pixel y, down positive
     * @param originDest receives a point on the near plane
     * @param dirDest    receives the unit direction into the scene
     */
    public void ray(float x, float y, Vector3f originDest, Vector3f dirDest) {
        viewProjection.unprojectRay(x, height - y, viewport, originDest, dirDest);
        dirDest.normalize();
    }

    /**
     * Projects a world point to the screen (after {@link #update}), for labels drawn over the image.
     *
     * @param x    world x
     * @param y    world y
     * @param z    world z
     * @param dest receives pixel x, pixel y (down positive), and depth in [0, 1] (outside: behind or clipped)
     * @return dest
     */
    public Vector3f project(float x, float y, float z, Vector3f dest) {
        viewProjection.project(x, y, z, viewport, dest);
        dest.y = height - dest.y;
        return dest;
    }

    /**
     * Copies another camera's whole state, matrices included.
     *
     * @param other the camera to copy
     * @return this
     */
    public Camera set(Camera other) {
        center.set(other.center);
        radius = other.radius;
        target.set(other.target);
        orientation.set(other.orientation);
        halfSize.set(other.halfSize);
        distance = other.distance;
        fitted = other.fitted;
        width = other.width;
        height = other.height;
        view.set(other.view);
        projection.set(other.projection);
        viewProjection.set(other.viewProjection);
        System.arraycopy(other.viewport, 0, viewport, 0, 4);
        return this;
    }

    /**
     * Where the camera looks from, to save with a project.
     *
     * @param dest 9 floats, receives target xyz, orientation quaternion xyzw, distance, fitted (1 or 0)
     * @return dest
     */
    public float[] pose(float[] dest) {
        dest[0] = target.x;
        dest[1] = target.y;
        dest[2] = target.z;
        dest[3] = orientation.x;
        dest[4] = orientation.y;
        dest[5] = orientation.z;
        dest[6] = orientation.w;
        dest[7] = distance;
        dest[8] = fitted ? 1 : 0;
        return dest;
    }

    /**
     * Looks from a saved pose (the scene's bounds stay as framed); call {@link #update} after.
     *
     * @param pose 9 floats as {@link #pose(float[])} gives
     */
    public void setPose(float[] pose) {
        target.set(pose[0], pose[1], pose[2]);
        // a saved pose is a unit quaternion already: normalizing again could change its last bits
        orientation.set(pose[3], pose[4], pose[5], pose[6]);
        distance = Math.max(0.02f * radius, Math.min(40f * radius, pose[7]));
        fitted = pose[8] != 0;
    }

    /** The distance at which every corner of the scene's box is inside the view, with a margin. */
    private float fitDistance() {
        float tx = MARGIN * (float) Math.tan(FOV_Y / 2) * width / height, ty = MARGIN * (float) Math.tan(FOV_Y / 2);
        float d = 0;
        for (int corner = 0; corner < 8; corner++) {
            from.set((corner & 1) == 0 ? -halfSize.x : halfSize.x, (corner & 2) == 0 ? -halfSize.y : halfSize.y,
                    (corner & 4) == 0 ? -halfSize.z : halfSize.z);
            orientation.transform(from);
            // a corner at view (x, y, z) fits when |x| <= tx (d - z) and |y| <= ty (d - z)
            d = Math.max(d, Math.max(Math.abs(from.x) / tx, Math.abs(from.y) / ty) + from.z);
        }
        return Math.max(d, 1.05f * radius);
    }

    private void trackballPoint(float x, float y, Vector3f dest) {
        float s = Math.min(width, height);
        float px = (2 * x - width) / s, py = (height - 2 * y) / s;
        float r2 = px * px + py * py;
        // sphere near the centre, hyperbolic sheet outside it (Bell's trackball): no jump at the rim
        float pz = r2 <= 0.5f ? (float) Math.sqrt(1 - r2) : 0.5f / (float) Math.sqrt(r2);
        dest.set(px, py, pz).normalize();
    }
}
