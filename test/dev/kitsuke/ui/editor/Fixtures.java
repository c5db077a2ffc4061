package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Outline;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.Piece;
import java.util.List;

/** Small patterns for the editor tests (metres). */
final class Fixtures {
    private Fixtures() {
    }

    /** A 20 x 30 cm rectangle centred at the origin of its frame, placed at (cx, cy). */
    static Piece rect(String name, double cx, double cy) {
        return new Piece(name, Outline.polygon(-0.1, -0.15, 0.1, -0.15, 0.1, 0.15, -0.1, 0.15)).withLayout(cx, cy, 0);
    }

    /** Two rectangles: "front" at (0.1, 0.15) spanning x 0..0.2, "back" at (0.4, 0.15) spanning x 0.3..0.5. */
    static Pattern twoRects() {
        return new Pattern(List.of(rect("front", 0.1, 0.15), rect("back", 0.4, 0.15)));
    }
}
