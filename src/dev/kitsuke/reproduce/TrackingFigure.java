package dev.kitsuke.reproduce;

import dev.kitsuke.bench.TorsoCloud;
import dev.kitsuke.bench.TrackerBenchmark;
import dev.kitsuke.body.Body;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.body.SurfaceTracker;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.render.ViewPreset;
import java.io.IOException;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Fig. 12: Skin-style tracking of the nearest body point against the exact (brute-force BVH) query,
 * for the benchmark's moving 10k-point cloud around the default body's torso: agreement, how often the
 * tracker fell back to the exact query, and the wall-clock time of both over the same steps (one run,
 * no warm-up: {@code kitsuke bench} measures {@code trackerSpeedup} properly). The picture shows the
 * cloud's last step, each point green where its tracked body point is the exact one, red where not.
 */
public final class TrackingFigure implements Figure {
    @Override
    public int[] numbers() {
        return new int[] {12};
    }

    @Override
    public String title() {
        return "Surface tracking vs brute-force nearest points";
    }

    @Override
    public String claim() {
        return "No brute-force test each frame: every cloth vertex tracks its nearest body point incrementally from the "
                + "last frame's (Skin), which is fast and finds the same points.";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        Body body = lab.body();
        int n = TrackerBenchmark.POINTS, steps = lab.settings().trackingSteps();
        TorsoCloud cloud = TorsoCloud.around(body, n, TrackerBenchmark.FRAMES, TrackerBenchmark.SEED);
        SurfaceTracker tracker = new SurfaceTracker(body);
        int[] tri = new int[n];
        float[] closest = new float[3 * n], normal = new float[3 * n], exact = new float[3 * n];
        tracker.init(cloud.at(0), n, tri, closest, normal);
        SurfacePoint sp = new SurfacePoint();
        long trackNanos = 0, exactNanos = 0, agree = 0, fallbacks = 0;
        double worst = 0;
        for (int step = 1; step <= steps; step++) {
            float[] pos = cloud.at(step);
            long t0 = System.nanoTime();
            fallbacks += tracker.update(pos, n, tri, closest, normal);
            long t1 = System.nanoTime();
            for (int i = 0; i < n; i++) {
                body.nearest(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], sp);
                exact[3 * i] = sp.x;
                exact[3 * i + 1] = sp.y;
                exact[3 * i + 2] = sp.z;
            }
            long t2 = System.nanoTime();
            trackNanos += t1 - t0;
            exactNanos += t2 - t1;
            for (int i = 0; i < n; i++) {
                double dx = exact[3 * i] - closest[3 * i], dy = exact[3 * i + 1] - closest[3 * i + 1], dz = exact[3 * i + 2] - closest[3 * i + 2];
                double d = Math.sqrt(dx * dx + dy * dy + dz * dz);
                if (d <= TrackerBenchmark.AGREE) agree++;
                worst = Math.max(worst, d);
            }
        }
        double total = (double) n * steps, agreement = agree / total, fallbackRate = fallbacks / total;
        double speedup = trackNanos > 0 ? (double) exactNanos / trackNanos : 0;
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("points", n);
        m.put("steps", steps);
        m.put("agreement", agreement);
        m.put("worstDistance", worst);
        m.put("fallbackRate", fallbackRate);
        m.put("trackerMillisPerStep", trackNanos / 1e6 / steps);
        m.put("exactMillisPerStep", exactNanos / 1e6 / steps);
        m.put("speedup", speedup);
        boolean asPaper = agreement >= 0.995 && speedup > 1;
        String finding = String.format(Locale.ROOT,
                "%d points over %d steps: the tracked point is the exact nearest point (within 1e-6 m) for %.2f %% of them "
                        + "(worst %.1f mm off), %.2f %% fell back to the exact query; one step takes %.2f ms tracked and %.2f ms "
                        + "by the exact query, %.1f× faster (one cold run; kitsuke bench gives trackerSpeedup). %s",
                n, steps, 100 * agreement, 1000 * worst, 100 * fallbackRate, trackNanos / 1e6 / steps, exactNanos / 1e6 / steps,
                speedup, asPaper ? "As the paper says: as good and faster." : "Not the paper's way; see the numbers.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            Overlay marks = marks(cloud.at(steps), closest, exact, n);
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(List.of(
                    lab.shot(null, null, null, marks, ViewPreset.FRONT, Pictures.UPPER_BODY),
                    lab.shot(null, null, null, marks, ViewPreset.BACK, Pictures.UPPER_BODY)),
                    List.of(String.format(Locale.ROOT, "front: tracked = exact for %.2f %% (green)", 100 * agreement), "back; red: not the exact point"))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }

    /** The cloud's last step: green where the tracked point is the exact one, red where not. */
    private static Overlay marks(float[] pos, float[] closest, float[] exact, int n) {
        float[] good = new float[3 * n], bad = new float[3 * n];
        int g = 0, b = 0;
        for (int i = 0; i < n; i++) {
            double dx = exact[3 * i] - closest[3 * i], dy = exact[3 * i + 1] - closest[3 * i + 1], dz = exact[3 * i + 2] - closest[3 * i + 2];
            boolean same = dx * dx + dy * dy + dz * dz <= TrackerBenchmark.AGREE * TrackerBenchmark.AGREE;
            if (same) System.arraycopy(pos, 3 * i, good, 3 * g++, 3); else System.arraycopy(pos, 3 * i, bad, 3 * b++, 3);
        }
        Overlay.Builder o = Overlay.builder();
        if (g > 0) o.points(Arrays.copyOf(good, 3 * g), 0x33CC55, 2);
        if (b > 0) o.points(Arrays.copyOf(bad, 3 * b), 0xE53935, 6);
        return o.build();
    }
}
