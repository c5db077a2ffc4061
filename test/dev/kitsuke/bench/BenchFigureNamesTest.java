package dev.kitsuke.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.lang.reflect.Field;
import java.lang.reflect.Method;
import java.util.Arrays;
import java.util.HashSet;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.Param;

/** Every figure of {@code kitsuke bench} names a benchmark that exists, and every kind of benchmark has a figure. */
class BenchFigureNamesTest {
    @Test
    void everyFigureNamesAnExistingBenchmarkWithParametersItRunsWith() throws Exception {
        for (BenchFigure f : BenchFigures.ALL) {
            check(f.benchmark());
            if (f.per() != null) check(f.per());
        }
    }

    @Test
    void meshingRelaxationTrackingWrapDragAndRenderingEachHaveAFigure() {
        Set<String> classes = new HashSet<>();
        for (BenchFigure f : BenchFigures.ALL) classes.add(f.benchmark().split(":")[0].replaceAll("\\.[^.]*$", ""));
        for (Class<?> c : new Class<?>[] {MesherBenchmark.class, RelaxBenchmark.class, TrackerBenchmark.class, WrapBenchmark.class,
            DragBenchmark.class, RenderBenchmark.class}) {
            assertThat(classes).as(c.getSimpleName()).contains(c.getName());
        }
    }

    /** {@code pkg.Class.method[:p=v,...]}: the method is a benchmark, each p a parameter that runs with v. */
    private static void check(String key) throws Exception {
        String[] parts = key.split(":");
        int dot = parts[0].lastIndexOf('.');
        Class<?> c = Class.forName(parts[0].substring(0, dot));
        Method m = c.getMethod(parts[0].substring(dot + 1));
        assertThat(m.isAnnotationPresent(Benchmark.class)).as(key).isTrue();
        if (parts.length < 2) return;
        for (String pv : parts[1].split(",")) {
            String[] kv = pv.split("=");
            Field field = c.getField(kv[0]);
            assertThat(Arrays.asList(field.getAnnotation(Param.class).value())).as(key).contains(kv[1]);
        }
    }
}
