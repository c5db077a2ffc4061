package dev.kitsuke.mesh;

import dev.kitsuke.io.BadInputException;
import dev.kitsuke.io.FileFaults;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/**
 * Reads Wavefront OBJ: {@code v}, {@code vt}, {@code vn} (read and checked, not kept), faces of any
 * size (fan-triangulated), negative (relative) indices, {@code g}/{@code o} groups, comments, CRLF.
 * Other statements ({@code mtllib}, {@code usemtl}, {@code s}, {@code l}, ...) are ignored.
 * <p>
 * Every fault is a {@link BadInputException} naming the file and line.
 */
public final class ObjReader {
    private final String name;
    private float[] v = new float[3 * 1024];
    private int nv;
    private float[] vt = new float[2 * 1024];
    private int nvt;
    private int nvn;
    private int[] tri = new int[3 * 2048];
    private int[] triUv = new int[3 * 2048];
    private int nt;
    private int[] triGroup = new int[2048];
    private int polygons;
    private final Map<String, Integer> groups = new LinkedHashMap<>();
    private int group = -1;

    private ObjReader(String name) {
        this.name = name;
    }

    /**
     * Reads an OBJ file.
     *
     * @param file the file
     * @return its mesh and groups
     * @throws BadInputException when the file cannot be read or is not a valid OBJ
     */
    public static ObjFile read(Path file) {
        byte[] bytes = FileFaults.readAll(file);
        return read(bytes, file.toString());
    }

    /**
     * Reads OBJ text from bytes.
     *
     * @param bytes the file's content (UTF-8 or ASCII)
     * @param name  the name to use in messages
     * @return its mesh and groups
     * @throws BadInputException when the content is not a valid OBJ
     */
    public static ObjFile read(byte[] bytes, String name) {
        return new ObjReader(name).parse(decode(bytes, name));
    }

    private static String decode(byte[] bytes, String name) {
        for (int i = 0; i < Math.min(bytes.length, 1 << 16); i++) {
            if (bytes[i] == 0) throw new BadInputException(name, "not a text file (NUL byte at offset " + i + ")");
        }
        try {
            return StandardCharsets.UTF_8.newDecoder()
                    .onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT)
                    .decode(ByteBuffer.wrap(bytes)).toString();
        } catch (CharacterCodingException e) {
            throw new BadInputException(name, "not a text file (invalid UTF-8)");
        }
    }

    private ObjFile parse(String text) {
        int lineNo = 0, start = 0, len = text.length();
        while (start <= len) {
            int end = text.indexOf('\n', start);
            if (end < 0) end = len;
            lineNo++;
            parseLine(text.substring(start, end), lineNo);
            start = end + 1;
        }
        if (nv == 0) throw new BadInputException(name, "empty mesh (no vertices): no 'v' lines, so not a Wavefront OBJ mesh");
        if (nt == 0) throw new BadInputException(name, "empty mesh (no faces)");
        int[] t = Arrays.copyOf(tri, nt * 3);
        TriMesh mesh = new TriMesh(Arrays.copyOf(v, nv * 3), t, perVertexUv(t));
        return new ObjFile(mesh, List.copyOf(groups.keySet()), Arrays.copyOf(triGroup, nt), polygons, cornerUv());
    }

    private void parseLine(String raw, int lineNo) {
        int hash = raw.indexOf('#');
        String line = (hash >= 0 ? raw.substring(0, hash) : raw).strip();
        if (line.isEmpty()) return;
        String[] tok = line.split("\\s+");
        switch (tok[0]) {
            case "v" -> {
                need(tok, 3, "vertex needs x y z", lineNo);
                if (nv * 3 + 3 > v.length) v = Arrays.copyOf(v, v.length * 2);
                for (int k = 0; k < 3; k++) v[nv * 3 + k] = number(tok[1 + k], lineNo);
                nv++;
            }
            case "vt" -> {
                need(tok, 1, "texture coordinate needs u [v]", lineNo);
                if (nvt * 2 + 2 > vt.length) vt = Arrays.copyOf(vt, vt.length * 2);
                vt[nvt * 2] = number(tok[1], lineNo);
                vt[nvt * 2 + 1] = tok.length > 2 ? number(tok[2], lineNo) : 0f;
                nvt++;
            }
            case "vn" -> {
                need(tok, 3, "normal needs x y z", lineNo);
                for (int k = 0; k < 3; k++) number(tok[1 + k], lineNo);
                nvn++;
            }
            case "f" -> face(tok, lineNo);
            case "g", "o" -> group = groupIndex(tok.length > 1 ? String.join(" ", Arrays.copyOfRange(tok, 1, tok.length)) : "default");
            default -> { }
        }
    }

    private void face(String[] tok, int lineNo) {
        int n = tok.length - 1;
        if (n < 3) throw new BadInputException(where(lineNo), "face needs at least 3 vertices, has " + n);
        int[] fv = new int[n], ft = new int[n];
        for (int i = 0; i < n; i++) {
            String[] parts = tok[1 + i].split("/", -1);
            fv[i] = index(parts[0], nv, "vertex", lineNo);
            ft[i] = parts.length > 1 && !parts[1].isEmpty() ? index(parts[1], nvt, "texture coordinate", lineNo) : -1;
            if (parts.length > 2 && !parts[2].isEmpty()) index(parts[2], nvn, "normal", lineNo);
        }
        if (group < 0) group = groupIndex("default");
        polygons++;
        for (int i = 1; i + 1 < n; i++) {
            if (nt * 3 + 3 > tri.length) {
                tri = Arrays.copyOf(tri, tri.length * 2);
                triUv = Arrays.copyOf(triUv, triUv.length * 2);
                triGroup = Arrays.copyOf(triGroup, triGroup.length * 2);
            }
            int[] corner = {0, i, i + 1};
            for (int k = 0; k < 3; k++) {
                tri[nt * 3 + k] = fv[corner[k]];
                triUv[nt * 3 + k] = ft[corner[k]];
            }
            triGroup[nt++] = group;
        }
    }

    /** The uv of each triangle corner, when every corner has one; else null. */
    private float[] cornerUv() {
        if (nvt == 0) return null;
        float[] uv = new float[nt * 6];
        for (int i = 0; i < nt * 3; i++) {
            int u = triUv[i];
            if (u < 0) return null;
            uv[2 * i] = vt[2 * u];
            uv[2 * i + 1] = vt[2 * u + 1];
        }
        return uv;
    }

    /** One uv per vertex when the file gives every corner of a vertex the same one; else null. */
    private float[] perVertexUv(int[] t) {
        if (nvt == 0) return null;
        int[] uvOf = new int[nv];
        Arrays.fill(uvOf, -1);
        for (int i = 0; i < t.length; i++) {
            int u = triUv[i];
            if (u < 0) return null;
            if (uvOf[t[i]] >= 0 && uvOf[t[i]] != u && (vt[2 * uvOf[t[i]]] != vt[2 * u] || vt[2 * uvOf[t[i]] + 1] != vt[2 * u + 1])) return null;
            uvOf[t[i]] = u;
        }
        float[] uv = new float[nv * 2];
        for (int i = 0; i < nv; i++) {
            if (uvOf[i] < 0) continue;
            uv[2 * i] = vt[2 * uvOf[i]];
            uv[2 * i + 1] = vt[2 * uvOf[i] + 1];
        }
        return uv;
    }

    private int groupIndex(String g) {
        return groups.computeIfAbsent(g, k -> groups.size());
    }

    private int index(String s, int count, String what, int lineNo) {
        int i;
        try {
            i = Integer.parseInt(s);
        } catch (NumberFormatException e) {
            throw new BadInputException(where(lineNo), "bad " + what + " index '" + s + "'");
        }
        int resolved = i < 0 ? count + i : i - 1;
        if (i == 0 || resolved < 0 || resolved >= count) {
            throw new BadInputException(where(lineNo), what + " index " + i + " out of range (" + count + " defined so far)");
        }
        return resolved;
    }

    private float number(String s, int lineNo) {
        float f;
        try {
            f = Float.parseFloat(s);
        } catch (NumberFormatException e) {
            // C libraries print nan and inf in lower case, which Java does not parse
            boolean notFinite = s.toLowerCase(java.util.Locale.ROOT).matches("[+-]?(nan|inf|infinity)");
            throw new BadInputException(where(lineNo), notFinite ? "coordinate is " + s + " (not finite)" : "bad number '" + s + "'");
        }
        if (!Float.isFinite(f)) throw new BadInputException(where(lineNo), "coordinate is " + s + " (not finite)");
        return f;
    }

    private void need(String[] tok, int n, String msg, int lineNo) {
        if (tok.length < n + 1) throw new BadInputException(where(lineNo), "missing coordinates: " + msg);
    }

    private String where(int lineNo) {
        return name + ":" + lineNo;
    }
}
