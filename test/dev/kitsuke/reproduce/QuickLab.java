package dev.kitsuke.reproduce;

/**
 * One lab with the quick settings and no pictures, shared by the figure tests of a run (the same JVM
 * runs them), so that the default T-shirt is wrapped once for all of them.
 */
final class QuickLab {
    private static Lab lab;

    private QuickLab() {
    }

    /** @return the shared lab */
    static synchronized Lab get() {
        if (lab == null) lab = new Lab(ReproduceSettings.quick(), null);
        return lab;
    }
}
