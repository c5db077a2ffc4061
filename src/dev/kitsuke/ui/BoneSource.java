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

    /**
     * @param b the body
     * @return its bones when they were found already, else null
     */
    synchronized BoneSet known(Body b) {
        return of == b ? bones : null;
    }

    /**
     * Takes saved bones for a body (a project opened), or forgets the bones kept.
     *
     * @param b     the body
     * @param saved its bones, or null to find them again when asked
     */
    synchronized void use(Body b, BoneSet saved) {
        bones = saved;
        of = saved == null ? null : b;
    }
}
