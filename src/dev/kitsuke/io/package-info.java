/**
 * What every reader of user input shares: {@link dev.kitsuke.io.BadInputException}, the one-line
 * report of a fault in a file, argument or edit.
 */
package dev.kitsuke.io;
