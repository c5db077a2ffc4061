/**
 * Triangle meshes on packed arrays ({@link dev.kitsuke.mesh.TriMesh}), their connectivity
 * ({@link dev.kitsuke.mesh.MeshTopology}) and Wavefront OBJ reading and writing.
 */
package dev.kitsuke.mesh;
