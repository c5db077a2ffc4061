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
 * Fig. 6: drags along the body move the whole garment: a sideways drag at the centre front turns the
 * T-shirt about the body (the back moves the other way); with a vertical row of pins down the centre
 * back on the wearer's right, inside the armhole, the same drag leaves the cloth by the pins and the
 * right sleeve beyond them still (the drag is attenuated by the distance to the pins).
 */
public final class PinRowFigure implements Figure {
    /** The sideways drag, metres (toward the wearer's left). */
    public static final float SHIFT = 0.08f;
    /** The pin row runs down the back at this x, metres: the wearer's right, inside the armhole. */
    static final float ROW_X = -0.13f;

    @Override
    public int[] numbers() {
        return new int[] {6};
    }

    @Override
    public String title() {
        return "Drags with pins: turning the garment, a pin row on the back";
    }

    @Override
    public String claim() {
        return "The drag is propagated over the whole garment along the body, so the garment slides or turns about the "
                + "body; pins block the propagation, so a vertical row of pins on the back keeps the right sleeve still.";
    }

    @Override
    public FigureReport run(Lab lab) throws IOException {
        WrapResult r = lab.tshirt();
        int g = DragSetup.front(r, 1.10f);
        float[] start = r.state().pos;
        float[] to = DragSetup.by(r.state(), g, SHIFT, 0, 0);
        ClothState pinned = r.state().copy();
        for (float y = 1.34f; y >= 0.95f; y -= 0.03f) Pins.pin(pinned, ROW_X, y, -0.3f);
        ClothState free = DragSetup.drag(lab, r, r.state(), g, to, DragMode.SURFACE, PinMode.ATTENUATED);
        ClothState held = DragSetup.drag(lab, r, pinned, g, to, DragMode.SURFACE, PinMode.ATTENUATED);
        boolean[] front = GarmentMeasures.pieceVertices(r.mesh(), DefaultPatterns.FRONT);
        boolean[] back = GarmentMeasures.pieceVertices(r.mesh(), DefaultPatterns.BACK);
        boolean[] right = GarmentMeasures.pieceVertices(r.mesh(), DefaultPatterns.RIGHT_SLEEVE);
        double frontX = GarmentMeasures.meanShift(start, free.pos, front, 0), backX = GarmentMeasures.meanShift(start, free.pos, back, 0);
        double rightFree = GarmentMeasures.meanDisplacement(start, free.pos, right);
        double rightHeld = GarmentMeasures.meanDisplacement(start, held.pos, right);
        double backHeld = GarmentMeasures.meanDisplacement(start, held.pos, back);
        double backFree = GarmentMeasures.meanDisplacement(start, free.pos, back);
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("drag", SHIFT);
        m.put("freeFrontMeanShiftX", frontX);
        m.put("freeBackMeanShiftX", backX);
        m.put("pins", Pins.count(pinned.pinned));
        m.put("freeRightSleeveDisplacement", rightFree);
        m.put("pinnedRightSleeveDisplacement", rightHeld);
        m.put("freeBackDisplacement", backFree);
        m.put("pinnedBackDisplacement", backHeld);
        m.put("grabbedMovedPinned", GarmentMeasures.displacement(start, held.pos, g));
        boolean turns = frontX > 0 && backX < 0;
        boolean asPaper = turns && rightHeld < 0.5 * rightFree;
        String finding = String.format(Locale.ROOT,
                "8 cm toward the wearer's left at the centre front: the front moves %+.1f cm in x and the back %+.1f cm, %s. "
                        + "With %d pins down the back on the right the right sleeve moves %.1f cm instead of %.1f cm, the back %.1f cm "
                        + "instead of %.1f cm. %s",
                100 * frontX, 100 * backX, turns ? "so the garment turns about the body" : "so it does not turn about the body",
                Pins.count(pinned.pinned), 100 * rightHeld, 100 * rightFree, 100 * backHeld, 100 * backFree,
                asPaper ? "As the paper says."
                        : turns ? "The row holds the back behind it but not the whole sleeve: the drag fades toward the pins "
                        + "and stays faint past them, but it reaches the sleeve around the front, where there are none."
                        : "Not the paper's way; see the numbers.");
        List<String> pictures = new ArrayList<>();
        if (lab.draws()) {
            List<BufferedImage> panels = new ArrayList<>();
            for (ClothState s : List.of(free, held)) {
                int[] heat = GarmentMeasures.heat(r.model().tri, GarmentMeasures.displacements(start, s.pos), SHIFT);
                Overlay marks = DragSetup.pins(Overlay.builder(), s).build();
                panels.add(lab.shot(r.model().tri, s.pos, heat, marks, ViewPreset.FRONT, Pictures.UPPER_BODY));
                panels.add(lab.shot(r.model().tri, s.pos, heat, marks, ViewPreset.BACK, Pictures.UPPER_BODY));
            }
            pictures.add(lab.pictures().write(id() + ".png", Pictures.row(panels,
                    List.of("turning, front", "turning, back", "pin row on the back, front", "pin row, back"))));
        }
        return new FigureReport(id(), title(), claim(), finding, asPaper, m, pictures);
    }
}
