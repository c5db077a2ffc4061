package dev.kitsuke.reproduce;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.wrap.WrapListener;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import dev.kitsuke.wrap.Wrapper;
import java.awt.image.BufferedImage;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;

/**
 * What the figures share: the default body with its fitted bones (as the window fits them), the
 * settings, the wraps already made (by name, so that figures comparing against the default T-shirt
 * wrap it once) and, when drawing, the pictures.
 * <p>
 * A cached {@link WrapResult} is shared: a figure that changes a garment works on
 * {@code result.state().copy()}. Not thread-safe.
 */
public final class Lab {
    private final ReproduceSettings settings;
    private final Body body;
    private final BoneSet bones;
    private final Pictures pictures;
    private final Map<String, WrapResult> wraps;
    /** Processor time of each wrap in {@link #wraps}, milliseconds. */
    private final Map<String, Long> cpuMillis;

    /**
     * @param settings how finely to compute
     * @param pictures where pictures go, or null to draw none
     */
    public Lab(ReproduceSettings settings, Pictures pictures) {
        this.settings = settings;
        this.pictures = pictures;
        body = BodyLoader.loadDefault(new ArrayList<>());
        bones = BoneSet.fit(body);
        wraps = new HashMap<>();
        cpuMillis = new HashMap<>();
    }

    private Lab(Lab other, Pictures pictures) {
        settings = other.settings;
        body = other.body;
        bones = other.bones;
        wraps = other.wraps;
        cpuMillis = other.cpuMillis;
        this.pictures = pictures;
    }

    /**
     * @param to where pictures go
     * @return a lab drawing into them, sharing this one's body, bones and wraps
     */
    public Lab drawing(Pictures to) {
        return new Lab(this, to);
    }

    /** @return the settings */
    public ReproduceSettings settings() {
        return settings;
    }

    /** @return the default body, metres */
    public Body body() {
        return body;
    }

    /** @return its fitted bones */
    public BoneSet bones() {
        return bones;
    }

    /** @return whether pictures are drawn */
    public boolean draws() {
        return pictures != null;
    }

    /** @return the pictures (only when {@link #draws()}) */
    public Pictures pictures() {
        if (pictures == null) throw new IllegalStateException("this lab draws no pictures");
        return pictures;
    }

    /**
     * A wrap request with the defaults and the settings' relaxation.
     *
     * @param pattern     the pattern with its strokes
     * @param bodyStrokes the body strokes
     * @param edgeLength  cloth edge length, metres
     * @return the request (growth along the body, the default clearance)
     */
    public WrapRequest request(Pattern pattern, List<float[]> bodyStrokes, double edgeLength) {
        return WrapRequest.of(body, bones, pattern, bodyStrokes, edgeLength).withRelaxIterations(settings.relaxIterations());
    }

    /** @return the request for the default T-shirt at the settings' edge length */
    public WrapRequest tshirtRequest() {
        DefaultScene scene = DefaultScene.create();
        return request(scene.pattern(), scene.bodyStrokes(), settings.edgeLength());
    }

    /**
     * Wraps once per name: a second call with the same name gives the first result.
     *
     * @param name    names the request (the same name must mean the same request)
     * @param request the request
     * @return the garment (do not change its state: copy it)
     */
    public WrapResult wrap(String name, WrapRequest request) {
        WrapResult r = wraps.get(name);
        if (r == null) {
            ThreadMXBean threads = ManagementFactory.getThreadMXBean();
            long cpu = threads.getCurrentThreadCpuTime();
            r = Wrapper.wrap(request, WrapListener.NONE);
            wraps.put(name, r);
            if (cpu >= 0) cpuMillis.put(name, (threads.getCurrentThreadCpuTime() - cpu) / 1_000_000);
        }
        return r;
    }

    /**
     * The processor time of a wrap made by {@link #wrap} (the wrap runs on one thread): unlike its wall-clock
     * time it does not grow when other work shares the machine, so a verdict on the paper's seconds can use it.
     *
     * @param name the wrap's name
     * @return milliseconds, or the wrap's wall-clock time where the JVM cannot measure a thread's time
     */
    public long cpuMillis(String name) {
        Long ms = cpuMillis.get(name);
        return ms != null ? ms : wraps.get(name).millis();
    }

    /**
     * Wraps the sleeveless top once at the coarse edge length and forgets it, so that the compiler has
     * seen the wrap before the figures time theirs.
     */
    public void warmUp() {
        DefaultScene s = DefaultScene.sleevelessTop();
        Wrapper.wrap(request(s.pattern(), s.bodyStrokes(), settings.coarseEdgeLength()), WrapListener.NONE);
    }

    /** @return the default T-shirt wrapped on the default body */
    public WrapResult tshirt() {
        return wrap("tshirt", tshirtRequest());
    }

    /**
     * A picture of a cloth on the default body (only when {@link #draws()}).
     *
     * @param tri    #F*3 cloth triangles, or null for the body alone
     * @param pos    #V*3 positions
     * @param rgb    #F triangle colours, or null for the front and back colours
     * @param marks  strokes and pins, or null
     * @param view   where from
     * @param frame  the box to frame ({@link Pictures#UPPER_BODY}, ...)
     * @return the picture
     */
    public BufferedImage shot(int[] tri, float[] pos, int[] rgb, Overlay marks, ViewPreset view, float[] frame) {
        return pictures().view(body.mesh(), tri, pos, rgb, null, marks, view, frame);
    }
}
