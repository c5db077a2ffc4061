package dev.kitsuke.scenario;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.pattern.Piece;
import dev.kitsuke.pattern.io.ImportedPattern;
import java.util.ArrayList;
import java.util.List;

/**
 * Finds the piece a scenario stroke names. In this order: a piece's full name; the last dot-separated
 * part of its name (FreeSewing's {@code teagan.front} answers to {@code front}); the file element it came
 * from (an SVG path id, a GarmentCode panel name; the first piece made from it); a 0-based index.
 */
public final class PieceResolver {
    private PieceResolver() {
    }

    /**
     * @param pattern the imported pattern
     * @param ref     the name or index as written in the scenario
     * @param where   what to name in a message ({@code s.json: strokes[0].piece})
     * @return the piece index
     * @throws BadInputException when no piece answers to the name, or several do
     */
    public static int resolve(ImportedPattern pattern, String ref, String where) {
        List<Piece> pieces = pattern.pattern().pieces();
        int found = unique(pieces, ref, where, false);
        if (found < 0) found = unique(pieces, ref, where, true);
        if (found >= 0) return found;
        for (int i = 0; i < pieces.size(); i++) {
            if (ref.equals(pattern.source(i))) return i;
        }
        if (ref.matches("\\d{1,9}")) {
            int i = Integer.parseInt(ref);
            if (i < pieces.size()) return i;
            throw new BadInputException(where, "piece index " + i + " is out of range 0.." + (pieces.size() - 1) + " (" + names(pieces) + ")");
        }
        throw new BadInputException(where, "no piece named '" + ref + "' (pieces: " + names(pieces) + ")");
    }

    private static int unique(List<Piece> pieces, String ref, String where, boolean lastPart) {
        List<Integer> hits = new ArrayList<>();
        for (int i = 0; i < pieces.size(); i++) {
            String n = pieces.get(i).name();
            if (ref.equals(lastPart ? n.substring(n.lastIndexOf('.') + 1) : n)) hits.add(i);
        }
        if (hits.size() > 1) {
            List<String> which = new ArrayList<>();
            for (int i : hits) which.add("'" + pieces.get(i).name() + "'");
            throw new BadInputException(where, "'" + ref + "' names several pieces (" + String.join(", ", which) + "): give the full name or the index");
        }
        return hits.isEmpty() ? -1 : hits.get(0);
    }

    private static String names(List<Piece> pieces) {
        List<String> out = new ArrayList<>();
        for (int i = 0; i < pieces.size(); i++) out.add(i + " '" + pieces.get(i).name() + "'");
        return String.join(", ", out);
    }
}
