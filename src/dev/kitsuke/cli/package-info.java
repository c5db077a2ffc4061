/**
 * The command line: {@code kitsuke} opens the window; sub-commands do the same work headless.
 */
package dev.kitsuke.cli;
