package dev.kitsuke.export;

import dev.kitsuke.io.BadInputException;

/**
 * The size of a picture to export, in pixels, each side 16..8192.
 *
 * @param width  pixels
 * @param height pixels
 */
public record ImageSize(int width, int height) {
    /** Smallest side, pixels. */
    public static final int MIN = 16;
    /** Largest side, pixels. */
    public static final int MAX = 8192;

    /**
     * @throws BadInputException when a side is out of range
     */
    public ImageSize {
        if (width < MIN || width > MAX || height < MIN || height > MAX) {
            throw new BadInputException("size", "each side must be " + MIN + ".." + MAX + " pixels, got " + width + "x" + height);
        }
    }

    /**
     * @param text  {@code WxH}, for example {@code 1920x1080} ({@code X} or {@code ×} too, spaces allowed)
     * @param where what to name in the message ({@code --size})
     * @return the size
     * @throws BadInputException when the text is not a size in range
     */
    public static ImageSize parse(String text, String where) {
        String[] parts = text.strip().split("\\s*[xX\u00d7]\\s*", -1);
        if (parts.length != 2 || !parts[0].matches("\\d{1,5}") || !parts[1].matches("\\d{1,5}")) {
            throw new BadInputException(where, "expected WIDTHxHEIGHT in pixels (e.g. 1600x1200), got '" + text + "'");
        }
        try {
            return new ImageSize(Integer.parseInt(parts[0]), Integer.parseInt(parts[1]));
        } catch (BadInputException e) {
            throw new BadInputException(where, e.reason());
        }
    }

    @Override
    public String toString() {
        return width + "x" + height;
    }
}
