package dev.kitsuke.mesh;

import java.util.List;

/**
 * What an OBJ file holds once read: the triangulated mesh and the groups its faces belong to.
 *
 * @param mesh       the mesh; {@code uv} is set when every vertex carries one texture coordinate
 * @param groups     group (or object) names in order of first use; "default" for faces before any
 * @param triGroup   #F, index into {@code groups} for each triangle
 * @param polygons   the number of faces in the file (before triangulation)
 * @param cornerUv   #F*6, the (u, v) of each triangle corner as the faces give them (a vertex on a texture
 *                   seam has several), or null when some corner has no {@code vt}
 */
public record ObjFile(TriMesh mesh, List<String> groups, int[] triGroup, int polygons, float[] cornerUv) {
}
