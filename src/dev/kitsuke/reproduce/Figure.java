package dev.kitsuke.reproduce;

import java.io.IOException;

/** One figure of the paper, or a family of figures that make one comparison. */
public interface Figure {
    /** @return the paper's figure numbers it covers, the first naming its files ({@code fig<first>}) */
    int[] numbers();

    /** @return the figure's subject, one line */
    String title();

    /** @return what the paper claims the figure shows, one or two sentences */
    String claim();

    /**
     * Measures the figure's comparison and, when the lab draws, writes its pictures.
     *
     * @param lab the shared body, garments and pictures
     * @return the figures measured
     * @throws IOException when a picture cannot be written
     */
    FigureReport run(Lab lab) throws IOException;

    /** @return the file stem: {@code fig} and the first number */
    default String id() {
        return "fig" + numbers()[0];
    }
}
