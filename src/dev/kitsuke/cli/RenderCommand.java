package dev.kitsuke.cli;

import dev.kitsuke.body.Body;
import dev.kitsuke.body.BodyLoader;
import dev.kitsuke.export.ExportTarget;
import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import dev.kitsuke.mesh.LengthUnit;
import dev.kitsuke.mesh.ObjReader;
import dev.kitsuke.mesh.TriMesh;
import dev.kitsuke.render.Camera;
import dev.kitsuke.render.GlUnavailableException;
import dev.kitsuke.render.PngCapture;
import dev.kitsuke.render.Renderer;
import dev.kitsuke.render.ViewPreset;
import java.awt.image.BufferedImage;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code kitsuke render}: draws a body from one side into a PNG, with no window (EGL or OSMesa
 * when there is no display).
 */
@Command(name = "render", mixinStandardHelpOptions = true,
        description = "Render a body OBJ to a PNG from the front, back or side (no display needed).")
public final class RenderCommand implements Callable<Integer> {
    /** Exit status when no OpenGL is available. */
    public static final int EXIT_NO_GL = 3;

    @Option(names = "--body", required = true, paramLabel = "FILE.obj", description = "the body mesh (metres, +Y up, +Z front)")
    Path body;

    @Option(names = "--out", required = true, paramLabel = "FILE.png", description = "the picture to write")
    Path out;

    @Option(names = "--view", defaultValue = "front", paramLabel = "front|back|side",
            converter = ViewConverter.class, description = "where to look from (default: ${DEFAULT-VALUE})")
    ViewPreset view;

    @Option(names = "--units", defaultValue = "auto", paramLabel = "m|dm|cm|mm|auto",
            description = "the body file's length unit; auto reads metres unless the height says otherwise (default: ${DEFAULT-VALUE})")
    String units;

    @Option(names = "--width", defaultValue = "800", description = "pixels (default: ${DEFAULT-VALUE})")
    int width;

    @Option(names = "--height", defaultValue = "1000", description = "pixels (default: ${DEFAULT-VALUE})")
    int height;

    @Override
    public Integer call() {
        if (width < 16 || width > 8192) throw new BadInputException("--width", "must be 16..8192, got " + width);
        if (height < 16 || height > 8192) throw new BadInputException("--height", "must be 16..8192, got " + height);
        LengthUnit unit = LengthUnit.parse(units, "--units");
        // a picture that cannot be written is refused before the body is read and drawn
        ExportTarget.check(out, ".png", "--out");
        FileFaults.checkWritable(out);
        List<String> warnings = new ArrayList<>();
        byte[] bytes = FileFaults.readAll(body);
        LengthUnit read = unit == LengthUnit.AUTO ? LengthUnit.detect(ObjReader.read(bytes, body.toString()).mesh()) : unit;
        Body loaded = BodyLoader.load(bytes, body.toString(), read, warnings);
        // the same check as a scenario's: a body no person's size is a mistake in its units, not a picture to draw
        read.checkHeight(LengthUnit.height(loaded.mesh()), unit == LengthUnit.AUTO ? body.toString() : "--units", body.toString());
        if (read != unit && read != LengthUnit.M) warnings.add(0, body + ": its height says " + read.symbol() + " (--units auto); read as " + read.symbol());
        for (String w : warnings) System.err.println("warning: " + w);
        TriMesh mesh = loaded.mesh();
        BufferedImage image;
        try (Renderer renderer = Renderer.open()) {
            renderer.setBody(mesh);
            Camera camera = new Camera();
            camera.frame(mesh.bounds(new float[6]));
            camera.preset(view);
            image = renderer.renderImage(camera, width, height);
        } catch (GlUnavailableException e) {
            System.err.println("kitsuke render: no OpenGL: " + e.getMessage());
            return EXIT_NO_GL;
        }
        FileFaults.write(out, () -> PngCapture.write(image, out));
        return 0;
    }

    /** Parses {@code front|back|side} (any case). */
    static final class ViewConverter implements picocli.CommandLine.ITypeConverter<ViewPreset> {
        @Override
        public ViewPreset convert(String value) {
            for (ViewPreset p : ViewPreset.values()) {
                if (p.name().equalsIgnoreCase(value)) return p;
            }
            throw new picocli.CommandLine.TypeConversionException("expected front, back or side, got '" + value + "'");
        }
    }
}
