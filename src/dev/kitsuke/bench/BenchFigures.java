package dev.kitsuke.bench;

import java.util.List;

/**
 * The figures {@code kitsuke bench} reports, each computed from benchmark scores. Add a row here next to
 * a new benchmark (mesher, wrap, drag, ...) to name its figure.
 */
public final class BenchFigures {
    private static final String PKG = "dev.kitsuke.bench.";

    /** Figure name to benchmark(s) and unit, in report order. */
    public static final List<BenchFigure> ALL = List.of(
            new BenchFigure("meshFrontMs", "ms", PKG + "MesherBenchmark.front:edgeLength=0.007", null, 1e6,
                    "mesh the T-shirt front at 7 mm edges, ~9.4k triangles (target <= 50 ms)"),
            new BenchFigure("meshTshirtMs", "ms", PKG + "MesherBenchmark.tshirt:edgeLength=0.01", null, 1e6,
                    "mesh the whole welded T-shirt at 1 cm edges, ~12k triangles"),
            new BenchFigure("relaxNsPerVertex", "ns/vertex", PKG + "RelaxBenchmark.iteration:threads=1", null, RelaxBenchmark.VERTICES,
                    "one relaxation iteration with collision on one thread, per cloth vertex (10k-vertex tube on the default body)"),
            new BenchFigure("relaxIterationMs", "ms", PKG + "RelaxBenchmark.iteration:threads=1", null, 1e6,
                    "one relaxation iteration with collision on one thread, 10k-vertex cloth (target <= 1.0 ms)"),
            new BenchFigure("relaxIterationThreadsMs", "ms", PKG + "RelaxBenchmark.iteration:threads=all", null, 1e6,
                    "the same on the solver threads the window uses (one per processor, at most 4)"),
            new BenchFigure("trackerSpeedup", "x", PKG + "TrackerBenchmark.exactQuery", PKG + "TrackerBenchmark.trackerUpdate", 1,
                    "exact BVH query time over Skin-style tracker update time, moving 10k-vertex cloth (target >= 10)"),
            new BenchFigure("wrapMs", "ms", PKG + "WrapBenchmark.wrap:threads=all", null, 1e6,
                    "Wrap of the default T-shirt (1.3 cm edges, about 8k triangles) on the default body, strokes to relaxed garment, "
                            + "on the window's solver threads (target <= 150 ms)"),
            new BenchFigure("wrapOneThreadMs", "ms", PKG + "WrapBenchmark.wrap:threads=1", null, 1e6, "the same Wrap on one thread"),
            new BenchFigure("dragEventMs", "ms", PKG + "DragBenchmark.event:threads=all", null, 1e6,
                    "one surface-drag event: propagation plus the default relaxation, ~10k-vertex T-shirt, on the window's solver threads "
                            + "(target <= 8 ms)"),
            new BenchFigure("dragEventOneThreadMs", "ms", PKG + "DragBenchmark.event:threads=1", null, 1e6, "the same drag event on one thread"),
            new BenchFigure("dragGrabMs", "ms", PKG + "DragBenchmark.grab:threads=1", null, 1e6,
                    "mouse-down of a surface drag: dependency tree and pin attenuation, ~10k-vertex T-shirt"),
            new BenchFigure("frameMs", "ms", PKG + "RenderBenchmark.bodyAndMovingClothFrame:size=640x640", null, 1e6,
                    "one offscreen 640x640 frame read back: the default body and a 9.8k-triangle cloth moving every frame"));

    private BenchFigures() {
    }
}
