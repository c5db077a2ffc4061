/**
 * Project files ({@code .kitsuke}): everything a dressing session holds (body reference, pattern,
 * strokes, bones, the garment as wrapped and moved, pins, camera and settings) as one JSON document
 * with a schema version. {@link dev.kitsuke.project.ProjectWriter} writes it atomically and
 * deterministically (save, open, save gives the same bytes); {@link dev.kitsuke.project.ProjectReader}
 * reads it back or refuses it with one line naming the file and the field. Recovery files for autosave
 * are found and written by {@link dev.kitsuke.project.RecoveryFiles}.
 */
package dev.kitsuke.project;
