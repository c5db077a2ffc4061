package dev.kitsuke.ui.view3d;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.render.Palette;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke;
import java.awt.BasicStroke;
import java.awt.Color;
import java.awt.FontMetrics;
import java.awt.Graphics2D;
import java.util.ArrayList;
import java.util.List;
import org.joml.Matrix4f;
import org.joml.Vector3f;

/**
 * The strokes of the 3D view as it shows them: body strokes in the stroke colour, cloth strokes in
 * their own colour, the selected one highlighted, each with its number in a disc at its first point the
 * view shows ({@link LabelSpotFinder}; none when the body or the cloth hides all of it), plus the stroke
 * being drawn. Body strokes are
 * resampled every centimetre and laid onto the surface, so they do not cut through curved parts;
 * cloth strokes follow the cloth as it moves.
 */
public final class StrokeLayer implements ViewPainter {
    /** Cloth strokes (a stroke on a dressed garment stands for a pattern stroke). */
    public static final int CLOTH_STROKE = 0x3DDC97;
    /** The selected stroke. */
    public static final int SELECTED = 0xFFD54F;
    private static final float STEP = 0.01f;
    private static final float WIDTH = 3f;
    private static final float SELECTED_WIDTH = 5f;

    private final Body body;
    private StrokeSet strokes = StrokeSet.EMPTY;
    private final List<float[]> shown = new ArrayList<>();
    private float[] clothPos;
    private int[] clothTri;
    private int selected = -1;
    private final List<float[]> preview = new ArrayList<>();
    private final LabelSpotFinder spots;
    private final float[] spot = new float[2];
    // the numbers' places as of the last paint (#S*2 pixel xy, NaN for none), kept while the view and strokes stay
    private float[] spotXy = new float[0];
    private boolean spotsStale = true;
    private final Matrix4f spotView = new Matrix4f();
    private final Matrix4f spotProjection = new Matrix4f();
    private int spotWidth;
    private int spotHeight;

    /** @param body the body the strokes lie on */
    public StrokeLayer(Body body) {
        this.body = body;
        spots = new LabelSpotFinder(body);
    }

    /**
     * @param set      the strokes
     * @param clothPos #V*3 the garment's positions now (not copied: pass a copy), or null without a garment
     * @param tri      #F*3 its triangles, or null
     */
    public void set(StrokeSet set, float[] clothPos, int[] tri) {
        strokes = set;
        this.clothPos = clothPos;
        clothTri = tri;
        if (selected >= set.size()) selected = -1;
        spotsStale = true;
        shown.clear();
        SurfacePoint sp = new SurfacePoint();
        for (SurfaceStroke s : set.strokes()) {
            if (s.surface() == SurfaceStroke.Surface.BODY) {
                shown.add(project(resample(s.points()), sp));
            } else if (clothPos != null) {
                shown.add(s.positions(clothPos, tri, new float[3 * s.pointCount()]));
            } else {
                shown.add(s.points());
            }
        }
    }

    /**
     * The garment moved: the numbers go where the view shows their strokes now (a body stroke the
     * garment hid may show, or one it uncovered be hidden). Strokes on the cloth follow it only through
     * {@link #set}.
     *
     * @param clothPos #V*3 the garment's positions now (not copied: pass a copy), or null without a garment
     * @param tri      #F*3 its triangles, or null
     */
    public void clothMoved(float[] clothPos, int[] tri) {
        this.clothPos = clothPos;
        clothTri = tri;
        spotsStale = true;
    }

    /** @return the strokes shown */
    public StrokeSet strokes() {
        return strokes;
    }

    /** @param i index of the selected stroke in {@link StrokeSet#strokes()}, or -1 for none */
    public void select(int i) {
        selected = i;
        spotsStale = true;
    }

    /** @return the selected stroke's index, or -1 */
    public int selected() {
        return selected;
    }

    /** @param lines #P*3 polylines of the stroke being drawn (empty when none) */
    public void setPreview(List<float[]> lines) {
        preview.clear();
        preview.addAll(lines);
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

    private float[] project(float[] pts, SurfacePoint sp) {
        for (int i = 0; i < pts.length; i += 3) {
            body.nearest(pts[i], pts[i + 1], pts[i + 2], sp);
            pts[i] = sp.x;
            pts[i + 1] = sp.y;
            pts[i + 2] = sp.z;
        }
        return pts;
    }

    /** @return the strokes (and the one being drawn) as overlay lines for the renderer */
    public Overlay overlay() {
        Overlay.Builder b = Overlay.builder();
        for (int i = 0; i < shown.size(); i++) {
            float[] s = shown.get(i);
            if (s.length < 6) continue;
            boolean cloth = strokes.strokes().get(i).surface() == SurfaceStroke.Surface.CLOTH;
            b.polyline(s, i == selected ? SELECTED : cloth ? CLOTH_STROKE : Palette.STROKE, i == selected ? SELECTED_WIDTH : WIDTH);
        }
        for (float[] p : preview) if (p.length >= 6) b.polyline(p, SELECTED, 3f);
        return b.build();
    }

    /**
     * The stroke whose line passes nearest a pixel, within a few pixels, of those the view shows there: a
     * stroke on the far side of the body (or under the garment), drawn where a near one is, is not picked
     * through it.
     *
     * @param camera the camera of the frame on screen
     * @param x      pixel x
     * @param y      pixel y
     * @param radius how near, pixels
     * @return its index in {@link StrokeSet#strokes()}, or -1
     */
    public int strokeAt(Camera camera, float x, float y, float radius) {
        int best = -1;
        double bestD = radius;
        Vector3f a = new Vector3f(), b = new Vector3f(), origin = new Vector3f(), dir = new Vector3f();
        // how far along the pixel's ray the first surface is: a stroke point well beyond it is hidden
        camera.ray(x, y, origin, dir);
        float front = Float.POSITIVE_INFINITY;
        dev.kitsuke.body.RayHits hits = new dev.kitsuke.body.RayHits();
        if (body.raycast(origin.x, origin.y, origin.z, dir.x, dir.y, dir.z, hits) > 0) front = hits.t(0);
        dev.kitsuke.wrap.ClothPicker.Hit cloth = new dev.kitsuke.wrap.ClothPicker.Hit();
        if (clothPos != null && dev.kitsuke.wrap.ClothPicker.pick(clothPos, clothTri, origin.x, origin.y, origin.z, dir.x, dir.y, dir.z, cloth)) {
            front = Math.min(front, cloth.t);
        }
        for (int i = 0; i < shown.size(); i++) {
            float[] s = shown.get(i);
            for (int p = 0; p + 3 < s.length; p += 3) {
                camera.project(s[p], s[p + 1], s[p + 2], a);
                camera.project(s[p + 3], s[p + 4], s[p + 5], b);
                if (a.z < 0 || a.z > 1 || b.z < 0 || b.z > 1) continue;
                double d = segmentDistance(x, y, a.x, a.y, b.x, b.y);
                if (d >= bestD) continue;
                // the segment's depth along the ray, at its end nearer the pixel
                int q = Math.hypot(a.x - x, a.y - y) <= Math.hypot(b.x - x, b.y - y) ? p : p + 3;
                float depth = (s[q] - origin.x) * dir.x + (s[q + 1] - origin.y) * dir.y + (s[q + 2] - origin.z) * dir.z;
                if (depth > front + LabelSpotFinder.HIDDEN_SLACK) continue;
                bestD = d;
                best = i;
            }
        }
        return best;
    }

    private static double segmentDistance(double px, double py, double ax, double ay, double bx, double by) {
        double ux = bx - ax, uy = by - ay, l2 = ux * ux + uy * uy;
        double t = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * ux + (py - ay) * uy) / l2)) : 0;
        return Math.hypot(px - ax - t * ux, py - ay - t * uy);
    }

    /**
     * Where a stroke's number goes ({@link LabelSpotFinder}).
     *
     * @param camera the camera of the frame
     * @param k      index of the stroke in {@link StrokeSet#strokes()}
     * @param dest   receives pixel x and y
     * @return whether the view shows some of the stroke
     */
    boolean labelSpot(Camera camera, int k, float[] dest) {
        return spots.find(camera, shown.get(k), (k == selected ? SELECTED_WIDTH : WIDTH) / 2, clothPos, clothTri, dest);
    }

    private void updateSpots(Camera camera) {
        if (!spotsStale && spotView.equals(camera.view()) && spotProjection.equals(camera.projection())
                && spotWidth == camera.width() && spotHeight == camera.height()) return;
        if (spotXy.length != 2 * shown.size()) spotXy = new float[2 * shown.size()];
        for (int k = 0; k < shown.size(); k++) {
            boolean shows = labelSpot(camera, k, spot);
            spotXy[2 * k] = shows ? spot[0] : Float.NaN;
            spotXy[2 * k + 1] = shows ? spot[1] : Float.NaN;
        }
        spotView.set(camera.view());
        spotProjection.set(camera.projection());
        spotWidth = camera.width();
        spotHeight = camera.height();
        spotsStale = false;
    }

    @Override
    public void paint(Graphics2D g, Camera camera) {
        FontMetrics fm = g.getFontMetrics();
        updateSpots(camera);
        for (int k = 0; k < shown.size(); k++) {
            float sx = spotXy[2 * k], sy = spotXy[2 * k + 1];
            if (Float.isNaN(sx)) continue;
            SurfaceStroke stroke = strokes.strokes().get(k);
            String text = String.valueOf(stroke.order());
            int d = Math.max(fm.getHeight(), fm.stringWidth(text) + 8);
            int rgb = stroke.surface() == SurfaceStroke.Surface.CLOTH ? CLOTH_STROKE : Palette.STROKE;
            g.setColor(new Color(rgb));
            int x0 = Math.round(sx - d / 2f), y0 = Math.round(sy - d / 2f);
            // cloth strokes get a square badge, body strokes a disc: the two numberings are told apart at a glance
            if (stroke.surface() == SurfaceStroke.Surface.CLOTH) {
                g.fillRoundRect(x0, y0, d, d, 6, 6);
            } else {
                g.fillOval(x0, y0, d, d);
            }
            if (k == selected) {
                g.setColor(new Color(SELECTED));
                g.setStroke(new BasicStroke(2f));
                g.drawOval(x0 - 3, y0 - 3, d + 6, d + 6);
            }
            g.setColor(stroke.surface() == SurfaceStroke.Surface.CLOTH ? Color.BLACK : Color.WHITE);
            g.drawString(text, sx - fm.stringWidth(text) / 2f, sy + fm.getAscent() / 2f - 1);
        }
    }
}
