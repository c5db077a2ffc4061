package dev.kitsuke.bench;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.SurfacePoint;
import dev.kitsuke.body.SurfaceTracker;
import java.util.ArrayList;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.Warmup;

/**
 * Skin-style tracking against the exact BVH query, for a moving 10k-point cloud around the default
 * body's torso ({@link TorsoCloud}): one operation is one step of the motion for all points.
 * {@code trackerSpeedup} = time of {@link #exactQuery} / time of {@link #trackerUpdate}.
 * {@link #agreement} gives the fraction of tracked points equal to the exact nearest point.
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MICROSECONDS)
@Warmup(iterations = 5, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class TrackerBenchmark {
    /** Points in the cloud. */
    public static final int POINTS = 10_000;
    /** Frames of the motion (it runs back and forth over them). */
    public static final int FRAMES = 60;
    /** Seed of the cloud. */
    public static final long SEED = 12;
    /** Distance within which a tracked point counts as the exact nearest point, metres. */
    public static final double AGREE = 1e-6;

    private Body body;
    private TorsoCloud cloud;
    private SurfaceTracker tracker;
    private int[] tri;
    private float[] closest;
    private float[] normal;
    private final SurfacePoint exact = new SurfacePoint();
    private long trackerStep;
    private long exactStep;

    /** Loads the default body, builds the cloud and tracks its first frame. */
    @Setup
    public void setup() {
        body = BodyLoader.loadDefault(new ArrayList<>());
        cloud = TorsoCloud.around(body, POINTS, FRAMES, SEED);
        tracker = new SurfaceTracker(body);
        tri = new int[POINTS];
        closest = new float[3 * POINTS];
        normal = new float[3 * POINTS];
        tracker.init(cloud.at(0), POINTS, tri, closest, normal);
    }

    /** @return fallbacks of one tracker step over all points */
    @Benchmark
    public int trackerUpdate() {
        return tracker.update(cloud.at(++trackerStep), POINTS, tri, closest, normal);
    }

    /** @return a checksum of one step of exact BVH queries over all points */
    @Benchmark
    public float exactQuery() {
        float[] pos = cloud.at(++exactStep);
        float sum = 0;
        for (int i = 0; i < POINTS; i++) sum += body.nearest(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], exact).distance;
        return sum;
    }

    /**
     * The agreement figure: the fraction of (point, step) pairs whose tracked point lies within
     * {@link #AGREE} of the exact nearest point, over {@code steps} steps of the benchmark's motion.
     *
     * @param body  the body
     * @param steps steps of the motion to run
     * @return {agreement fraction, BVH fallbacks per point and step}
     */
    public static double[] agreement(Body body, int steps) {
        TorsoCloud cloud = TorsoCloud.around(body, POINTS, FRAMES, SEED);
        SurfaceTracker tracker = new SurfaceTracker(body);
        int[] tri = new int[POINTS];
        float[] closest = new float[3 * POINTS];
        float[] normal = new float[3 * POINTS];
        tracker.init(cloud.at(0), POINTS, tri, closest, normal);
        SurfacePoint s = new SurfacePoint();
        long agree = 0, fallbacks = 0;
        for (int step = 1; step <= steps; step++) {
            float[] pos = cloud.at(step);
            fallbacks += tracker.update(pos, POINTS, tri, closest, normal);
            for (int i = 0; i < POINTS; i++) {
                body.nearest(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], s);
                double dx = s.x - closest[3 * i], dy = s.y - closest[3 * i + 1], dz = s.z - closest[3 * i + 2];
                if (dx * dx + dy * dy + dz * dz <= AGREE * AGREE) agree++;
            }
        }
        double total = (double) POINTS * steps;
        return new double[] {agree / total, fallbacks / total};
    }
}
