package dev.kitsuke.scenario;

import dev.kitsuke.drag.DragMode;
import java.util.List;
import java.util.OptionalInt;

/**
 * One entry of a scenario's {@code "steps"}, run in order after the wrap (README, "Scenario format").
 * Points are in metres in the body's frame (the scenario's own coordinates once its body units are applied).
 */
public sealed interface Step {
    /**
     * {@code {"pin": [[x,y,z], ...]}}: pins the cloth vertex nearest to each point.
     *
     * @param points #P*3 packed xyz
     */
    record Pin(float[] points) implements Step {
    }

    /**
     * {@code {"unpin": [[x,y,z], ...]}}: unpins the cloth vertex nearest to each point.
     *
     * @param points #P*3 packed xyz
     */
    record Unpin(float[] points) implements Step {
    }

    /**
     * {@code {"drag": {"from": [x,y,z], "to": [x,y,z], "mode": "surface", "moves": 20}}}: grabs the cloth
     * vertex nearest to {@code from} and drags it to {@code to} taken to the body surface, in {@code moves}
     * mouse events.
     *
     * @param from  3 floats
     * @param to    3 floats
     * @param mode  the drag mode
     * @param moves mouse events, &gt;= 1
     */
    record Drag(float[] from, float[] to, DragMode mode, int moves) implements Step {
    }

    /**
     * {@code {"relax": n}}: n relaxation iterations.
     *
     * @param iterations n &gt;= 0
     */
    record Relax(int iterations) implements Step {
    }

    /**
     * {@code {"wrap": {"strokes": [{"cloth": [[x,y,z], ...], "body": [[x,y,z], ...]}, ...], "relaxIterations": n}}}:
     * wraps the garment again with strokes drawn on the dressed cloth paired with strokes on the body (Fig. 3;
     * Wrap with strokes on the garment in the window).
     *
     * @param strokes         the stroke pairs in order (at least one)
     * @param relaxIterations relaxation after growth, or empty for the scenario's {@code relaxIterations}
     */
    record Wrap(List<ClothStroke> strokes, OptionalInt relaxIterations) implements Step {
        /**
         * @param strokes         the pairs (copied)
         * @param relaxIterations the relaxation, or empty
         */
        public Wrap {
            strokes = List.copyOf(strokes);
        }
    }

    /**
     * One pair of a {@link Wrap} step: a stroke on the dressed cloth and its partner on the body.
     *
     * @param cloth #P*3 packed xyz, each point taken to the nearest point of the garment's surface, P &gt;= 2
     * @param body  #Q*3 packed xyz, each point taken to the nearest body surface point, Q &gt;= 2
     */
    record ClothStroke(float[] cloth, float[] body) {
    }

    /** @return the step's name in the file: pin, unpin, drag, relax or wrap */
    default String kind() {
        if (this instanceof Pin) return "pin";
        if (this instanceof Unpin) return "unpin";
        if (this instanceof Drag) return "drag";
        if (this instanceof Wrap) return "wrap";
        return "relax";
    }

    /** The names a scenario file uses for steps. */
    List<String> KINDS = List.of("pin", "unpin", "drag", "relax", "wrap");
}
