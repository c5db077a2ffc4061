/**
 * Reading and writing patterns: SVG ({@link dev.kitsuke.pattern.io.SvgPatternReader}, FreeSewing output
 * included), GarmentCode specification JSON ({@link dev.kitsuke.pattern.io.GarmentCodeReader}) and SVG
 * export ({@link dev.kitsuke.pattern.io.SvgPatternWriter}). Importers convert to metres; a file they cannot
 * use gives a {@link dev.kitsuke.io.BadInputException} naming the element and the reason.
 */
package dev.kitsuke.pattern.io;
