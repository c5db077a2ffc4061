package dev.kitsuke.reproduce;

import java.util.List;

/** Every reproduced figure, in the paper's order. */
public final class Figures {
    private Figures() {
    }

    /** @return one instance of each figure */
    public static List<Figure> all() {
        return List.of(new ScreenFigure(), new LinesFigure(), new RewrapFigure(), new GalleryFigure(), new DragModesFigure(),
                new PinRowFigure(), new RollUpFigure(), new GrowthFigure(), new PropagationFigure(), new PinAttenuationFigure(),
                new TrackingFigure(), new BonesFigure(), new RefinementFigure());
    }

    /**
     * @param number a figure number of the paper, 1 to 15
     * @return the figure that covers it, or null for none
     */
    public static Figure covering(int number) {
        for (Figure f : all()) {
            for (int n : f.numbers()) if (n == number) return f;
        }
        return null;
    }
}
