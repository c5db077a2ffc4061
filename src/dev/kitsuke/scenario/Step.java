package dev.kitsuke.scenario;

import dev.kitsuke.drag.DragMode;
import java.util.List;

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

    /** @return the step's name in the file: pin, unpin, drag or relax */
    default String kind() {
        if (this instanceof Pin) return "pin";
        if (this instanceof Unpin) return "unpin";
        if (this instanceof Drag) return "drag";
        return "relax";
    }

    /** The names a scenario file uses for steps. */
    List<String> KINDS = List.of("pin", "unpin", "drag", "relax");
}
