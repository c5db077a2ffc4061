package dev.kitsuke.ui;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.cloth.ClothQuality;
import dev.kitsuke.cloth.RelaxParams;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.wrap.ClothStrokeConverter;
import dev.kitsuke.wrap.GrowthMode;
import dev.kitsuke.wrap.StrokeSet;
import dev.kitsuke.wrap.SurfaceStroke.Surface;
import dev.kitsuke.wrap.UnstrokedPieceCheck;
import dev.kitsuke.wrap.WrapRequest;
import dev.kitsuke.wrap.WrapResult;
import java.awt.Component;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.stream.Collectors;
import javax.swing.JOptionPane;
import javax.swing.SwingUtilities;
import javax.swing.SwingWorker;

/**
 * Runs Wrap for the left pane, one at a time, off the event thread: the growth shows in the view and
 * the status bar, Cancel (or a refusal, or a failure) shows the garment before again and posts no
 * edit, and a finished wrap shows the new garment and posts one edit of the scene (the garments and
 * strokes before and after). Event thread.
 */
final class WrapRunner {
    /** What the runner needs of the pane. */
    interface Host {
        /** @return the scene now */
        DressingPane.Scene scene();

        /** @return the editor's pattern and the wrap settings, now */
        Settings settings();

        /** The growing cloth replaces the garment in the view: stop relaxing it and working on it. */
        void suspend();

        /**
         * Shows a garment (or none) with strokes, posting no edit, and goes on relaxing it when Relax is on.
         *
         * @param g       the garment
         * @param strokes the strokes
         */
        void put(Garment g, StrokeSet strokes);

        /** Told when a wrap starts or ends (the actions' states follow). */
        void changed();

        /** @param s shows a scene again (undo, redo of a wrap) */
        void show(DressingPane.Scene s);
    }

    /**
     * What a wrap is made from besides the scene.
     *
     * @param pattern    the editor's pattern (a wrap again makes its own from the cloth strokes)
     * @param edgeLength the cloth edge length to mesh with, metres
     * @param flat       whether the cloth grows flat from the placed part (Fig. 8 left), for comparison
     * @param refine     whether the wrap refines the cloth (adaptive √3)
     */
    record Settings(Pattern pattern, double edgeLength, boolean flat, boolean refine) {
        /** @return the request for a body, its bones, a pattern and body strokes, with these settings */
        WrapRequest request(Body b, BoneSet bones, Pattern p, List<float[]> onBody) {
            WrapRequest r = WrapRequest.of(b, bones, p, onBody, edgeLength).withRefine(refine);
            return flat ? r.withGrowth(GrowthMode.FROM_CLOTH) : r;
        }
    }

    private final Component parent;
    private final StatusBar status;
    private final GarmentView shown;
    private final BoneSource bones;
    private final DressingHistory history;
    private final Host host;
    private WrapTask task;

    /**
     * @param parent  where refusal dialogs go
     * @param status  the status bar
     * @param shown   the garment view (it shows the growth)
     * @param bones   the body's bones
     * @param history where a finished wrap's edit goes
     * @param host    the pane
     */
    WrapRunner(Component parent, StatusBar status, GarmentView shown, BoneSource bones, DressingHistory history, Host host) {
        this.parent = parent;
        this.status = status;
        this.shown = shown;
        this.bones = bones;
        this.history = history;
        this.host = host;
    }

    /** @return whether a wrap runs */
    boolean running() {
        return task != null;
    }

    /** Cancels a running wrap, as the Cancel button does. */
    void cancel() {
        if (task != null) status.cancel();
    }

    /** Asks a running wrap to stop (the window closes). */
    void shutDown() {
        if (task != null) task.requestCancel();
    }

    /**
     * Starts a wrap (nothing while one runs, or without a body): the editor's pattern with body strokes
     * 1..n, or, with strokes on the garment, those cloth strokes as the pattern's strokes (wrap again,
     * Fig. 3). Bad strokes are refused with a one-line message and change nothing.
     *
     * @return the running task, or null when none was started
     */
    SwingWorker<WrapResult, ?> start() {
        DressingPane.Scene at = host.scene();
        if (task != null || at.body() == null) return null;
        StrokeSet set = at.strokes();
        Garment before = at.garment();
        boolean again = before != null && set.count(Surface.CLOTH) > 0;
        Settings settings = host.settings();
        Pattern p;
        try {
            p = again ? ClothStrokeConverter.toPattern(before.pattern(), before.result(), set) : settings.pattern();
        } catch (BadInputException e) {
            refused(e.getMessage());
            return null;
        }
        // a wrap again pairs the cloth strokes (now the pattern's) with the body strokes by rank as well
        String unpaired = unpaired(p, set, again);
        if (unpaired != null) {
            refused(unpaired);
            return null;
        }
        Body b = at.body();
        Path file = at.bodyFile();
        List<float[]> onBody = set.bodyPoints();
        host.suspend();
        WrapTask t = new WrapTask(() -> settings.request(b, bones.bonesFor(b, file), p, onBody), new WrapTask.View() {
            @Override
            public void frame(WrapTask.Frame f) {
                status.progress(String.format(Locale.ROOT, "%s %.0f%%", f.phase(), 100 * f.fraction()), f.fraction());
                shown.growth(f);
            }

            @Override
            public void finished(WrapResult r) {
                ended();
                DressingPane.Scene from = host.scene();
                // another body was opened meanwhile: this garment belongs to the old one
                if (from.body() != b) return;
                dressed(new Garment(r, p, b, bones.bonesFor(b, file), RelaxParams.defaults()), again, from, settings.refine());
            }

            @Override
            public void refused(String message) {
                unwrapped(b, before, () -> WrapRunner.this.refused(message));
            }

            @Override
            public void cancelled() {
                unwrapped(b, before, () -> status.show("Wrap cancelled: the scene is as it was before"));
            }

            @Override
            public void failed(Throwable e) {
                unwrapped(b, before, () -> status.error("Wrap failed: " + e));
            }
        }, shown.threads());
        task = t;
        host.changed();
        status.startProgress("wrapping\u2026", t::requestCancel);
        status.show((again ? "Wrapping again with " + set.count(Surface.CLOTH) + " cloth strokes" : "Wrapping") + "\u2026 (Esc or Cancel stops)");
        t.execute();
        return t;
    }

    private void ended() {
        task = null;
        status.endProgress();
        host.changed();
    }

    private void refused(String message) {
        status.error("Cannot wrap: " + message);
        JOptionPane.showMessageDialog(SwingUtilities.getWindowAncestor(parent), message, "Cannot wrap", JOptionPane.WARNING_MESSAGE);
    }

    /**
     * Pattern stroke k pairs with body stroke k. The wrap pairs them by rank, so numbers that differ
     * between the sides (a body stroke deleted and 5 drawn: 1, 2, 4, 5) would pair other strokes than the
     * labels show; such strokes, and strokes that one side has and the other not, are refused by the
     * numbers the views show.
     *
     * @param p     the pattern, or on a wrap again the cloth strokes as the pattern's
     * @param set   the strokes of the 3D view
     * @param again whether it is a wrap again (the other side is the cloth)
     * @return the message, or null when the numbers pair up (or the pattern has no stroke: the wrap says so itself)
     */
    static String unpaired(Pattern p, StrokeSet set, boolean again) {
        List<Integer> onPattern = p.strokes().stream().map(s -> s.order()).sorted().toList();
        List<Integer> onBody = set.sorted(Surface.BODY).stream().map(s -> s.order()).toList();
        if (onPattern.isEmpty() || onPattern.equals(onBody)) return null;
        String side = again ? "cloth" : "pattern";
        if (onBody.isEmpty()) return "No strokes on the body: draw body strokes " + numbers(onPattern) + " (Draw, K), the partners of the " + side + "'s";
        List<Integer> bodyAlone = without(onBody, onPattern), sideAlone = without(onPattern, onBody);
        StringBuilder m = new StringBuilder(onPattern.size() == onBody.size() ? "Stroke numbers do not pair up: " : "");
        m.append(count(onPattern.size())).append(" on the ").append(side).append(" (").append(numbers(onPattern)).append("), ")
                .append(onBody.size()).append(" on the body (").append(numbers(onBody)).append("): ");
        if (!bodyAlone.isEmpty()) m.append(alone("body", bodyAlone)).append(" no partner on the ").append(side);
        if (!bodyAlone.isEmpty() && !sideAlone.isEmpty()) m.append(", ");
        if (!sideAlone.isEmpty()) m.append(alone(side, sideAlone)).append(" none on the body");
        // as many on each side: numbers to mend (N); else strokes to draw or delete
        return m.append(onPattern.size() == onBody.size() ? " (select a stroke, in either pane, and press N to give it its partner's number)"
                : " (delete the strokes not to pair, or draw their partners)").toString();
    }

    private static String numbers(List<Integer> n) {
        return n.stream().map(String::valueOf).collect(Collectors.joining(", "));
    }

    private static String count(int n) {
        return n == 1 ? "1 stroke" : n + " strokes";
    }

    /** The numbers of a that b lacks, as many times as a has them more. */
    private static List<Integer> without(List<Integer> a, List<Integer> b) {
        List<Integer> left = new java.util.ArrayList<>(a);
        for (Integer k : b) left.remove(k);
        return left;
    }

    /** "body stroke 3 has", "body strokes 2 and 4 have". */
    private static String alone(String side, List<Integer> n) {
        if (n.size() == 1) return side + " stroke " + n.get(0) + " has";
        return side + " strokes " + numbers(n.subList(0, n.size() - 1)) + " and " + n.get(n.size() - 1) + " have";
    }

    /** A wrap on body b ended without a garment: shows the garment before it again, and says why (no edit). */
    private void unwrapped(Body b, Garment before, Runnable say) {
        ended();
        DressingPane.Scene now = host.scene();
        // another body was opened meanwhile: its scene stays
        if (now.body() != b) return;
        host.put(before, now.strokes());
        say.run();
    }

    private void dressed(Garment g, boolean again, DressingPane.Scene from, boolean refine) {
        // cloth strokes name triangles of the garment they were drawn on: a new garment drops them
        host.put(g, from.strokes().without(Surface.CLOTH));
        history.scene(again ? "Wrap again" : "Wrap", from, host.scene(), host::show);
        ClothQuality q = g.quality();
        int split = q.triangles() - g.result().mesh().triangleCount();
        // Refine only splits where an edge may cut into the body: at fine edge lengths that can be nowhere
        String refined = !refine ? "" : split > 0 ? String.format(Locale.ROOT, " (+%,d triangles from refining)", split)
                : ", none refined (no edge can cut into the body)";
        String line = wrapped(again ? "Wrapped again" : "Wrapped", g.result().millis(), q, refined);
        String twisted = UnstrokedPieceCheck.hint(g.pattern(), g.result());
        if (twisted != null) status.warning(line + "; " + twisted);
        else if (q.meetsBars()) status.show(line);
        else status.warning(line);
    }

    /**
     * What the status bar says after a wrap: short when the garment meets the quality bars, else which
     * bars it misses, first, as the command line's "(quality bars not met)" does.
     *
     * @param verb    "Wrapped" or "Wrapped again"
     * @param millis  how long it took
     * @param q       the garment's quality
     * @param refined what refining added, after the triangles or the time ("" when Refine is off)
     * @return one line
     */
    static String wrapped(String verb, long millis, ClothQuality q, String refined) {
        String head = String.format(Locale.ROOT, "%s in %.1f s", verb, millis / 1000.0);
        if (q.meetsBars()) return String.format(Locale.ROOT, "%s: %,d cloth triangles%s, within the quality bars", head, q.triangles(), refined);
        List<String> missed = new ArrayList<>();
        if (q.nanVertices() > 0) missed.add(String.format(Locale.ROOT, "%,d vertices not numbers", q.nanVertices()));
        if (q.penetratingVertices() > 0) missed.add(String.format(Locale.ROOT, "%,d vertices inside the body", q.penetratingVertices()));
        if (q.crossingEdges() > 0) missed.add(String.format(Locale.ROOT, "%,d edges through the body", q.crossingEdges()));
        if (q.flippedTriangles() > 0) missed.add(String.format(Locale.ROOT, "%,d flipped", q.flippedTriangles()));
        if (q.edgeStrainMax() > ClothQuality.MAX_EDGE_STRAIN) missed.add(String.format(Locale.ROOT, "strain max %.0f %%", 100 * q.edgeStrainMax()));
        // the mean only where the maximum is within its bar: the line stays short enough to read whole
        if (q.edgeStrainMax() <= ClothQuality.MAX_EDGE_STRAIN && q.edgeStrainMean() > ClothQuality.MAX_MEAN_EDGE_STRAIN) missed.add(String.format(Locale.ROOT, "strain mean %.1f %%", 100 * q.edgeStrainMean()));
        return head + refined + " \u2014 quality bars not met: " + String.join(", ", missed);
    }
}
