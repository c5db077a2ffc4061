package dev.kitsuke.ui;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BoneSet;
import dev.kitsuke.io.BadInputException;
import java.nio.file.Path;
import java.util.ArrayList;

/**
 * The bones the relaxation keeps cloth edges out of, for the body shown: its sidecar beside the OBJ,
 * else fitted, else none; kept for the last body asked about. Any thread (wraps ask on theirs).
 */
final class BoneSource {
    private BoneSet bones;
    private Body of;

    /**
     * @param b    the body
     * @param file its OBJ, or null for the embedded default
     * @return its bones
     */
    synchronized BoneSet bonesFor(Body b, Path file) {
        if (bones != null && of == b) return bones;
        BoneSet fitted;
        try {
            fitted = file == null ? BoneSet.fit(b) : BoneSet.loadOrFit(file, b, new ArrayList<>());
        } catch (BadInputException e) {
            fitted = BoneSet.none();
        }
        bones = fitted;
        of = b;
        return fitted;
    }
}
