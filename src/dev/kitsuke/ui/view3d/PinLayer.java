package dev.kitsuke.ui.view3d;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.RayHits;
import dev.kitsuke.render.Camera;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.Graphics2D;
import org.joml.Vector3f;

/**
 * Draws the garment's pins over the 3D view: a red head with a white rim at each pinned vertex, hollow
 * where the body hides it. Pins never move, so the layer keeps their positions from when they were set.
 */
public final class PinLayer implements ViewPainter {
    /** Radius of a pin head, pixels. */
    static final int RADIUS = 5;
    private static final Color HEAD = new Color(0xE0303A);

    private final Body body;
    private final Vector3f screen = new Vector3f();
    private final Vector3f origin = new Vector3f();
    private final Vector3f dir = new Vector3f();
    private final RayHits hits = new RayHits();
    private float[] pins = new float[0];

    /** @param body the body (it hides pins behind it) */
    public PinLayer(Body body) {
        this.body = body;
    }

    /** @param pos #P*3 the pinned vertices' positions (kept, not copied) */
    public void set(float[] pos) {
        pins = pos;
    }

    /** @return how many pins it draws */
    public int count() {
        return pins.length / 3;
    }

    @Override
    public void paint(Graphics2D g, Camera camera) {
        g.setStroke(new BasicStroke(1.5f));
        for (int i = 0; i < pins.length; i += 3) {
            camera.project(pins[i], pins[i + 1], pins[i + 2], screen);
            if (screen.z < 0 || screen.z > 1) continue;
            int x = Math.round(screen.x), y = Math.round(screen.y);
            camera.ray(x, y, origin, dir);
            float dx = pins[i] - origin.x, dy = pins[i + 1] - origin.y, dz = pins[i + 2] - origin.z;
            float far = (float) Math.sqrt(dx * dx + dy * dy + dz * dz);
            // hidden when the body is hit clearly before the pin along the ray
            boolean hidden = body.raycast(origin.x, origin.y, origin.z, dir.x, dir.y, dir.z, hits) > 0 && hits.t(0) < far - 0.01f;
            if (!hidden) {
                g.setColor(HEAD);
                g.fillOval(x - RADIUS, y - RADIUS, 2 * RADIUS, 2 * RADIUS);
            }
            g.setColor(hidden ? HEAD : Color.WHITE);
            g.drawOval(x - RADIUS, y - RADIUS, 2 * RADIUS, 2 * RADIUS);
        }
    }
}
