package dev.kitsuke.ui.view3d;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.RayHits;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.render.Palette;
import java.awt.Color;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.util.ArrayList;
import java.util.List;
import org.joml.Vector3f;

/**
 * Correspondence strokes on the body, as the 3D view shows them: each polyline resampled every
 * centimetre and laid onto the surface (so it does not cut through curved parts), drawn as an
 * overlay line, with its number at its start (hidden when the body is in front of it).
 */
public final class BodyStrokes implements ViewPainter {
    private static final float STEP = 0.01f;

    private final Body body;
    private final List<float[]> onSurface = new ArrayList<>();
    private final Vector3f screen = new Vector3f();
    private final Vector3f origin = new Vector3f();
    private final Vector3f dir = new Vector3f();
    private final RayHits hits = new RayHits();

    /**
     * @param body    the body the strokes lie on
     * @param strokes stroke k + 1 at index k, #P*3 packed xyz, metres
     */
    public BodyStrokes(Body body, List<float[]> strokes) {
        this.body = body;
        SurfacePoint sp = new SurfacePoint();
        for (float[] s : strokes) onSurface.add(project(body, resample(s), sp));
    }

    private static float[] resample(float[] s) {
        List<Float> out = new ArrayList<>();
        for (int i = 0; i + 3 < s.length; i += 3) {
            float dx = s[i + 3] - s[i], dy = s[i + 4] - s[i + 1], dz = s[i + 5] - s[i + 2];
            int n = Math.max(1, (int) Math.ceil(Math.sqrt(dx * dx + dy * dy + dz * dz) / STEP));
            for (int k = 0; k < n; k++) {
                float t = (float) k / n;
                out.add(s[i] + t * dx);
                out.add(s[i + 1] + t * dy);
                out.add(s[i + 2] + t * dz);
            }
        }
        for (int k = s.length - 3; k < s.length; k++) out.add(s[k]);
        float[] r = new float[out.size()];
        for (int i = 0; i < r.length; i++) r[i] = out.get(i);
        return r;
    }

    private static float[] project(Body body, float[] pts, SurfacePoint sp) {
        for (int i = 0; i < pts.length; i += 3) {
            body.nearest(pts[i], pts[i + 1], pts[i + 2], sp);
            pts[i] = sp.x;
            pts[i + 1] = sp.y;
            pts[i + 2] = sp.z;
        }
        return pts;
    }

    /** @return the strokes as overlay lines */
    public Overlay overlay() {
        Overlay.Builder b = Overlay.builder();
        for (float[] s : onSurface) if (s.length >= 6) b.polyline(s, Palette.STROKE, 3f);
        return b.build();
    }

    /** Whether the body hides a point on its surface: the ray to it enters the body well before it (3 cm: a grazing ray may clip the skin near the point). */
    private boolean hidden(Camera camera, float x, float y, float z) {
        camera.ray(screen.x, screen.y, origin, dir);
        float t = origin.distance(x, y, z);
        return body.raycast(origin.x, origin.y, origin.z, dir.x, dir.y, dir.z, hits) > 0 && hits.t(0) < t - 0.03f;
    }

    @Override
    public void paint(Graphics2D g, Camera camera) {
        FontMetrics fm = g.getFontMetrics();
        for (int k = 0; k < onSurface.size(); k++) {
            float[] s = onSurface.get(k);
            camera.project(s[0], s[1], s[2], screen);
            if (screen.z < 0 || screen.z > 1 || hidden(camera, s[0], s[1], s[2])) continue;
            String text = String.valueOf(k + 1);
            int d = Math.max(fm.getHeight(), fm.stringWidth(text) + 8);
            g.setColor(new Color(Palette.STROKE));
            g.fillOval(Math.round(screen.x - d / 2f), Math.round(screen.y - d / 2f), d, d);
            g.setColor(Color.WHITE);
            g.drawString(text, screen.x - fm.stringWidth(text) / 2f, screen.y + fm.getAscent() / 2f - 1);
        }
    }
}
