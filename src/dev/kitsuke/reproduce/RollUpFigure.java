package dev.kitsuke.reproduce;

import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.drag.DragMode;
import dev.kitsuke.drag.PinMode;
import dev.kitsuke.drag.Pins;
import dev.kitsuke.pattern.DefaultPatterns;
import dev.kitsuke.render.Overlay;
import dev.kitsuke.render.ViewPreset;
import dev.kitsuke.wrap.WrapResult;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Fig. 7: rolling up: the hem of the dressed T-shirt dragged up at the centre front, with a row of
 * pins across the chest and without; the pins hold the cloth above them while the hem rises.
 */
public final class RollUpFigure implements Figure {
    /** The upward drag, metres. */
    public static final float LIFT = 0.08f;
    /** Height of the pin row across the chest, metres. */
    static final float ROW_Y = 1.17f;

    @Override
    public int[] numbers() {
        return new int[] {7};
    }

    @Override
    public String title() {
        return "Pins and drags: rolling up";
    }

    @Override
    public String claim() {
        return "Pins combined with drags allow manipulations such as turning the cloth on the body and rolling it up.";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        WrapResult r = lab.tshirt();
        int g = DragSetup.front(r, 0.97f);
        float[] start = r.state().pos;
        float[] to = DragSetup.by(r.state(), g, 0, LIFT, 0);
        ClothState pinned = r.state().copy();
        for (float x = -0.15f; x <= 0.151f; x += 0.03f) Pins.pin(pinned, x, ROW_Y, 0.3f);
        ClothState free = DragSetup.drag(lab, r, r.state(), g, to, DragMode.SURFACE, PinMode.ATTENUATED);
        ClothState held = DragSetup.drag(lab, r, pinned, g, to, DragMode.SURFACE, PinMode.ATTENUATED);
        boolean[] front = GarmentMeasures.pieceVertices(r.mesh(), DefaultPatterns.FRONT);
        boolean[] hem = band(start, front, 0.90f, 1.0f), chest = band(start, front, ROW_Y + 0.03f, ROW_Y + 0.12f);
        double hemFree = GarmentMeasures.meanShift(start, free.pos, hem, 1), hemHeld = GarmentMeasures.meanShift(start, held.pos, hem, 1);
        double chestFree = GarmentMeasures.meanShift(start, free.pos, chest, 1), chestHeld = GarmentMeasures.meanShift(start, held.pos, chest, 1);
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("lift", LIFT);
        m.put("pins", Pins.count(pinned.pinned));
        m.put("freeHemRise", hemFree);
        m.put("freeChestRise", chestFree);
        m.put("pinnedHemRise", hemHeld);
        m.put("pinnedChestRise", chestHeld);
        boolean asPaper = hemHeld > 0.01 && Math.abs(chestHeld) < 0.5 * Math.abs(chestFree);
        String finding = String.format(Locale.ROOT,
                "The hem dragged up 8 cm at the centre front. Without pins the front's hem rises %.1f cm and its chest above y = %.2f m "
                        + "%.1f cm (the whole garment slides up); with %d pins across the chest the hem rises %.1f cm and the chest "
                        + "%.1f cm. %s",
                100 * hemFree, ROW_Y + 0.03f, 100 * chestFree, Pins.count(pinned.pinned), 100 * hemHeld, 100 * chestHeld,
                asPaper ? "As the paper says, the pins hold the cloth above them while the hem rolls up."
                        : "Not the paper's way; see the numbers.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            List<BufferedImage> panels = new ArrayList<>();
            for (ClothState s : List.of(free, held)) {
                Overlay marks = DragSetup.pins(Overlay.builder(), s).build();
                panels.add(lab.shot(r.model().tri, s.pos, null, marks, ViewPreset.FRONT, Pictures.UPPER_BODY));
            }
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(panels, List.of("hem up, no pins", "hem up, pins across the chest"))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }

    /** The vertices of a piece whose height lies in [lo, hi]. */
    private static boolean[] band(float[] pos, boolean[] piece, float lo, float hi) {
        boolean[] in = new boolean[piece.length];
        for (int v = 0; v < in.length; v++) in[v] = piece[v] && pos[3 * v + 1] >= lo && pos[3 * v + 1] <= hi;
        return in;
    }
}
