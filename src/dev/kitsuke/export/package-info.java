/**
 * Export of the dressed character to the formats other tools read: the garment as Wavefront OBJ + MTL
 * with texture coordinates from the pattern ({@link ObjExporter}), body and garment as glTF 2.0 binary
 * ({@link GltfExporter}), and the checks on what the user asked for ({@link ExportTarget}, {@link ImageSize}).
 * The pattern goes out as SVG through {@link dev.kitsuke.pattern.io.SvgPatternWriter}, pictures of the 3D
 * view through {@link dev.kitsuke.render.PngCapture}. Every file is written atomically.
 */
package dev.kitsuke.export;
