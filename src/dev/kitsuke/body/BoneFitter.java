package dev.kitsuke.body;

final class BoneFitter {
    private BoneFitter() {
    }

    static BoneSet fit(Body body) {
        throw new UnsupportedOperationException();
    }
}
