package dev.kitsuke.body;

import dev.kitsuke.mesh.MeshTopology;
import dev.kitsuke.mesh.TriMesh;
import java.util.List;
import java.util.Locale;

/**
 * Looks at a body's shells on loading: turns inward-facing shells the right way out, and says in
 * warning lines what else there is (small shells inside the outer one, shells beside it, holes).
 */
final class ShellReport {
    private static final int INSIDE = 0, PARTLY = 1, AGAINST = 2, APART = 3;
    /** Vertices looked at per shell. */
    private static final int SAMPLES = 12;
    /** A shell outside the outer one that comes this near it lies against it (in a pocket, such as the mouth), metres. */
    private static final double AGAINST_DISTANCE = 0.02;

    private ShellReport() {
    }

    /**
     * @param mesh     the body, metres
     * @param name     the file name for the messages
     * @param warnings receives the lines
     * @return the mesh, with every shell of negative volume reversed
     */
    static TriMesh orient(TriMesh mesh, String name, List<String> warnings) {
        MeshTopology topo = new MeshTopology(mesh);
        int nf = mesh.triangleCount();
        int[] comp = new int[nf];
        int nc = topo.triangleComponents(comp);
        float[] p = mesh.pos;
        int[] t = mesh.tri;
        float[] b = mesh.bounds(new float[6]);
        double ox = 0.5 * (b[0] + b[3]), oy = 0.5 * (b[1] + b[4]), oz = 0.5 * (b[2] + b[5]);
        double[] volume = new double[nc];
        double[] box = new double[nc * 6];
        for (int c = 0; c < nc; c++) {
            for (int k = 0; k < 3; k++) {
                box[6 * c + k] = Double.POSITIVE_INFINITY;
                box[6 * c + 3 + k] = Double.NEGATIVE_INFINITY;
            }
        }
        for (int f = 0; f < nf; f++) {
            int a = 3 * t[3 * f], bb = 3 * t[3 * f + 1], cc = 3 * t[3 * f + 2];
            double ax = p[a] - ox, ay = p[a + 1] - oy, az = p[a + 2] - oz;
            double bx = p[bb] - ox, by = p[bb + 1] - oy, bz = p[bb + 2] - oz;
            double cx = p[cc] - ox, cy = p[cc + 1] - oy, cz = p[cc + 2] - oz;
            volume[comp[f]] += (ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)) / 6;
            for (int v : new int[] {a, bb, cc}) {
                for (int k = 0; k < 3; k++) {
                    box[6 * comp[f] + k] = Math.min(box[6 * comp[f] + k], p[v + k]);
                    box[6 * comp[f] + 3 + k] = Math.max(box[6 * comp[f] + 3 + k], p[v + k]);
                }
            }
        }
        int outer = 0;
        for (int c = 1; c < nc; c++) if (diagonal(box, c) > diagonal(box, outer)) outer = c;

        int[] tri = t;
        int flipped = 0;
        for (int c = 0; c < nc; c++) if (volume[c] < 0) flipped++;
        if (flipped > 0) {
            tri = t.clone();
            for (int f = 0; f < nf; f++) {
                if (volume[comp[f]] >= 0) continue;
                int tmp = tri[3 * f + 1];
                tri[3 * f + 1] = tri[3 * f + 2];
                tri[3 * f + 2] = tmp;
            }
            warnings.add(String.format(Locale.ROOT, "%s: %d shell%s faced inward (negative volume) and %s turned outward",
                    name, flipped, flipped == 1 ? "" : "s", flipped == 1 ? "was" : "were"));
            mesh = new TriMesh(p, tri, mesh.uv);
        }

        // the other shells: inside the outer one (eyes, mouth) or beside it
        int[] holes = new int[nc];
        double[] largestHole = new double[nc];
        for (int[] loop : topo.boundaryLoops(mesh)) {
            int c = comp[topo.vertexTris[topo.vertexTriStart[loop[0]]]];
            holes[c]++;
            double len = 0;
            for (int i = 0; i < loop.length; i++) {
                int u = 3 * loop[i], w = 3 * loop[(i + 1) % loop.length];
                len += Math.sqrt(sq(p[u] - p[w]) + sq(p[u + 1] - p[w + 1]) + sq(p[u + 2] - p[w + 2]));
            }
            largestHole[c] = Math.max(largestHole[c], len);
        }
        // the other shells, each by a few of its vertices (SAMPLES): inside the outer one, partly (eyes in their sockets),
        // against it (a mouth cavity in the mouth's pocket) or apart from it (another object in the file)
        int open = 0;
        int[] where = new int[4];
        Body skin = nc > 1 ? shell(mesh, comp, outer) : null;
        int[] shellTris = new int[nc];
        for (int c : comp) shellTris[c]++;
        int[] seen = new int[nc];
        int[] samples = new int[nc];
        int[] in = new int[nc];
        double[] nearest = new double[nc];
        java.util.Arrays.fill(nearest, Double.POSITIVE_INFINITY);
        SurfacePoint sp = new SurfacePoint();
        for (int f = 0; f < nf; f++) {
            int c = comp[f];
            if (c == outer || seen[c]++ % Math.max(1, shellTris[c] / SAMPLES) != 0) continue;
            int v = 3 * mesh.tri[3 * f];
            float x = mesh.pos[v], y = mesh.pos[v + 1], z = mesh.pos[v + 2];
            samples[c]++;
            if (skin.windingNumber(x, y, z) > 0.5) in[c]++;
            else nearest[c] = Math.min(nearest[c], skin.nearest(x, y, z, sp).distance);
        }
        for (int c = 0; c < nc; c++) {
            if (c == outer) continue;
            if (holes[c] > 0) open++;
            where[in[c] == samples[c] ? INSIDE : in[c] > 0 ? PARTLY : nearest[c] <= AGAINST_DISTANCE ? AGAINST : APART]++;
        }
        if (nc > 1) warnings.add(otherShells(name, nc - 1, open, where));
        if (holes[outer] > 0) {
            warnings.add(String.format(Locale.ROOT, "%s: the outer shell has %d hole%s (the largest %.0f mm around); "
                    + "the inside test tolerates small holes", name, holes[outer], holes[outer] == 1 ? "" : "s", 1000 * largestHole[outer]));
        }
        if (topo.nonManifoldEdges > 0) {
            warnings.add(String.format(Locale.ROOT, "%s: %d edges have more than two triangles", name, topo.nonManifoldEdges));
        }
        return mesh;
    }

    /**
     * One line on the shells besides the outer one, what they are likely to be and what it means:
     * {@code b.obj: besides the body's outer surface there are 3 closed shells, 2 partly inside it and 1 just outside it
     * (as eyes in their sockets and a mouth cavity are); they are kept as body, so cloth keeps out of them too}.
     */
    private static String otherShells(String name, int n, int open, int[] where) {
        List<String> parts = new java.util.ArrayList<>();
        if (where[INSIDE] > 0) parts.add(where[INSIDE] + " inside it");
        if (where[PARTLY] > 0) parts.add(where[PARTLY] + " partly inside it");
        if (where[AGAINST] > 0) parts.add(where[AGAINST] + " just outside it");
        if (where[APART] > 0) parts.add(where[APART] + " apart from it (over " + Math.round(AGAINST_DISTANCE * 100) + " cm away)");
        String kind = open == 0 ? "closed" : open == n ? "open" : (n - open) + " closed and " + open + " open";
        String list = parts.size() == 1 ? parts.get(0) : String.join(", ", parts.subList(0, parts.size() - 1)) + " and " + parts.get(parts.size() - 1);
        String after = where[APART] > 0 ? ": remove from the file what is not the body" : "";
        String like = where[APART] == 0 && where[INSIDE] == 0 ? " (as eyes in their sockets and a mouth cavity are)" : "";
        return String.format(Locale.ROOT, "%s: besides the body's outer surface there %s %d %s shell%s, %s%s; they are kept as body, "
                + "so cloth keeps out of them too%s", name, n == 1 ? "is" : "are", n, kind, n == 1 ? "" : "s", list, like, after);
    }

    private static double sq(double x) {
        return x * x;
    }

    private static double diagonal(double[] box, int c) {
        return sq(box[6 * c + 3] - box[6 * c]) + sq(box[6 * c + 4] - box[6 * c + 1]) + sq(box[6 * c + 5] - box[6 * c + 2]);
    }

    /** The outer shell alone as a body, for its inside test and nearest points (hierarchical, so many shells load quickly). */
    private static Body shell(TriMesh mesh, int[] comp, int outer) {
        int count = 0;
        for (int c : comp) if (c == outer) count++;
        int[] tri = new int[3 * count];
        int k = 0;
        for (int f = 0; f < comp.length; f++) {
            if (comp[f] == outer) System.arraycopy(mesh.tri, 3 * f, tri, 3 * k++, 3);
        }
        return new Body(new TriMesh(mesh.pos, tri));
    }
}
