package dev.kitsuke.render;

import dev.kitsuke.io.AtomicFiles;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Path;
import javax.imageio.ImageIO;

/**
 * Writes frames as PNG files, atomically.
 */
public final class PngCapture {
    private PngCapture() {
    }

    /**
     * @param image the frame
     * @param file  the PNG file to write
     * @throws IOException when the file cannot be written; an older file is then left as it was
     */
    public static void write(BufferedImage image, Path file) throws IOException {
        // PNG without alpha: frames are opaque, and viewers then show them as they looked
        BufferedImage rgb = new BufferedImage(image.getWidth(), image.getHeight(), BufferedImage.TYPE_INT_RGB);
        rgb.getRaster().setDataElements(0, 0, image.getWidth(), image.getHeight(),
                image.getRaster().getDataElements(0, 0, image.getWidth(), image.getHeight(), null));
        AtomicFiles.write(file, out -> {
            if (!ImageIO.write(rgb, "png", out)) throw new IOException("no PNG writer");
        });
    }
}
