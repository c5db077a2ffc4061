/**
 * What every reader of user input shares: {@link dev.kitsuke.io.BadInputException}, the one-line
 * report of a fault in a file, argument or edit, and the words for the usual faults
 * ({@link dev.kitsuke.io.FileFaults} for missing or unreadable files, {@link dev.kitsuke.io.JsonFaults}
 * for damaged JSON).
 */
package dev.kitsuke.io;
