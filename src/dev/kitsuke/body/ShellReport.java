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
        int closed = 0, open = 0, within = 0;
        for (int c = 0; c < nc; c++) {
            if (c == outer) continue;
            if (holes[c] == 0) closed++;
            else open++;
            // judged by the middle of its bounds: eyes and a mouth sit in pockets of the head, partly out
            float mx = (float) (0.5 * (box[6 * c] + box[6 * c + 3]));
            float my = (float) (0.5 * (box[6 * c + 1] + box[6 * c + 4]));
            float mz = (float) (0.5 * (box[6 * c + 2] + box[6 * c + 5]));
            if (winding(mesh, comp, outer, mx, my, mz) > 0.5) within++;
        }
        if (nc > 1) {
            warnings.add(String.format(Locale.ROOT, "%s: %d closed and %d open shell%s besides the outer one kept "
                    + "(such as eyes or a mouth cavity; %d inside the outer shell, %d beside or in its pockets); "
                    + "they count as body", name, closed, open, nc - 1 == 1 ? "" : "s", within, nc - 1 - within));
        }
        if (holes[outer] > 0) {
            warnings.add(String.format(Locale.ROOT, "%s: the outer shell has %d hole%s (the largest %.0f mm around); "
                    + "the inside test tolerates small holes", name, holes[outer], holes[outer] == 1 ? "" : "s", 1000 * largestHole[outer]));
        }
        if (topo.nonManifoldEdges > 0) {
            warnings.add(String.format(Locale.ROOT, "%s: %d edges have more than two triangles", name, topo.nonManifoldEdges));
        }
        return mesh;
    }

    private static double sq(double x) {
        return x * x;
    }

    private static double diagonal(double[] box, int c) {
        return sq(box[6 * c + 3] - box[6 * c]) + sq(box[6 * c + 4] - box[6 * c + 1]) + sq(box[6 * c + 5] - box[6 * c + 2]);
    }

    /** Brute-force winding number of one shell at a point (a handful of calls per load). */
    private static double winding(TriMesh mesh, int[] comp, int shell, float x, float y, float z) {
        float[] tp = new float[9];
        double w = 0;
        for (int f = 0; f < comp.length; f++) {
            if (comp[f] != shell) continue;
            for (int k = 0; k < 3; k++) System.arraycopy(mesh.pos, 3 * mesh.tri[3 * f + k], tp, 3 * k, 3);
            w += Triangles.solidAngle(tp, 0, x, y, z);
        }
        return w / (4 * Math.PI);
    }
}
