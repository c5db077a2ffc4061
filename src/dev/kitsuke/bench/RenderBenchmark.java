package dev.kitsuke.bench;

import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.GlUnavailableException;
import dev.kitsuke.render.Renderer;
import dev.kitsuke.render.ViewPreset;
import java.util.ArrayList;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Fork;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Measurement;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.annotations.TearDown;
import org.openjdk.jmh.annotations.Warmup;

/**
 * One 3D-view frame, drawn offscreen and read back into ints, as the window shows it: the default
 * body (27k triangles) alone, and with a 9.8k-triangle cloth whose positions change every frame
 * (positions and normals uploaded, triangles kept). Needs OpenGL (EGL or OSMesa without a display).
 */
@State(Scope.Benchmark)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.MILLISECONDS)
@Warmup(iterations = 3, time = 1)
@Measurement(iterations = 5, time = 1)
@Fork(1)
public class RenderBenchmark {
    /** Viewport, pixels: "WIDTHxHEIGHT". */
    @Param({"640x640"})
    public String size;

    private static final int N = 70;

    private Renderer renderer;
    private final Camera camera = new Camera();
    private int width;
    private int height;
    private int[] argb;
    private float[] clothPos;
    private int[] clothTri;
    private int frame;

    /**
     * Opens the renderer and loads the default body.
     *
     * @throws GlUnavailableException when there is no OpenGL
     */
    @Setup(Level.Trial)
    public void setup() throws GlUnavailableException {
        String[] wh = size.split("x");
        width = Integer.parseInt(wh[0]);
        height = Integer.parseInt(wh[1]);
        argb = new int[width * height];
        TriMesh body = BodyLoader.loadDefault(new ArrayList<>()).mesh();
        renderer = Renderer.open();
        renderer.setBody(body);
        camera.frame(body.bounds(new float[6]));
        camera.preset(ViewPreset.FRONT);
        // an N x N grid 0.6 m wide in front of the torso
        clothPos = new float[(N + 1) * (N + 1) * 3];
        clothTri = new int[N * N * 6];
        int t = 0;
        for (int j = 0; j < N; j++) {
            for (int i = 0; i < N; i++) {
                int a = j * (N + 1) + i;
                int[] quad = {a, a + 1, a + N + 2, a, a + N + 2, a + N + 1};
                for (int q : quad) clothTri[t++] = q;
            }
        }
        moveCloth(0);
    }

    private void moveCloth(int phase) {
        for (int j = 0; j <= N; j++) {
            for (int i = 0; i <= N; i++) {
                int v = 3 * (j * (N + 1) + i);
                clothPos[v] = -0.3f + 0.6f * i / N;
                clothPos[v + 1] = 0.8f + 0.6f * j / N;
                clothPos[v + 2] = 0.25f + 0.02f * (float) Math.sin(0.3 * i + 0.1 * phase);
            }
        }
    }

    /** Closes the renderer. */
    @TearDown(Level.Trial)
    public void tearDown() {
        renderer.close();
    }

    /** @return the frame: the body alone */
    @Benchmark
    public int[] bodyFrame() {
        if (frame != 0) {
            renderer.clearCloth();
            frame = 0;
        }
        return renderer.renderArgb(camera, width, height, argb);
    }

    /** @return the frame: body plus cloth moved since the last frame */
    @Benchmark
    public int[] bodyAndMovingClothFrame() {
        if (frame == 0) renderer.setCloth(clothTri, clothPos);
        moveCloth(++frame);
        renderer.setClothPositions(clothPos);
        return renderer.renderArgb(camera, width, height, argb);
    }
}
