package dev.kitsuke.project;

import dev.kitsuke.wrap.GrowthMode;
import java.util.Map;
import java.util.Objects;
import java.util.SortedMap;
import java.util.TreeMap;

/**
 * A project's settings: the cloth edge length, how Wrap grows the garment, and named view toggles
 * (for example {@code wireframe}, {@code bones}, {@code strainMap}). Immutable; toggles are kept in
 * name order, so files list them in a fixed order.
 *
 * @param edgeLength cloth edge length to mesh with, metres
 * @param growth     how Wrap grows a garment
 * @param toggles    named on/off settings
 */
public record Settings(double edgeLength, GrowthMode growth, SortedMap<String, Boolean> toggles) {
    /** Shortest edge length a project may ask for, metres (as the scenario format). */
    public static final double MIN_EDGE = 0.002;
    /** Longest edge length, metres. */
    public static final double MAX_EDGE = 0.2;

    /**
     * @throws IllegalArgumentException when the edge length is outside [{@link #MIN_EDGE}, {@link #MAX_EDGE}]
     *                                  or a toggle name is not a plain identifier
     */
    public Settings {
        if (!(edgeLength >= MIN_EDGE && edgeLength <= MAX_EDGE)) {
            throw new IllegalArgumentException("edge length " + edgeLength + " m is outside " + MIN_EDGE + ".." + MAX_EDGE + " m");
        }
        Objects.requireNonNull(growth, "growth");
        for (String k : toggles.keySet()) {
            if (!k.matches("[A-Za-z][A-Za-z0-9]*")) throw new IllegalArgumentException("toggle name '" + k + "' is not a plain identifier");
        }
        toggles = java.util.Collections.unmodifiableSortedMap(new TreeMap<>(toggles));
    }

    /**
     * @param edgeLength metres
     * @param growth     growth mode
     * @param toggles    toggles (copied, sorted)
     * @return the settings
     */
    public static Settings of(double edgeLength, GrowthMode growth, Map<String, Boolean> toggles) {
        return new Settings(edgeLength, growth, new TreeMap<>(toggles));
    }

    /** @return the defaults: 1 cm edges, growth along the body, no toggles */
    public static Settings defaults() {
        return of(0.01, GrowthMode.ALONG_BODY, Map.of());
    }

    /**
     * @param name a toggle
     * @param otherwise its value when the project does not set it
     * @return its value
     */
    public boolean toggle(String name, boolean otherwise) {
        return toggles.getOrDefault(name, otherwise);
    }
}
