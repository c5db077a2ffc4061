/**
 * The paper's figures reproduced headless (Igarashi and Hughes, "Clothing Manipulation"; see
 * PAPER.md): one {@link dev.kitsuke.reproduce.Figure} per figure or family of figures measures the
 * comparison the figure makes on the default body and garments, and draws it when there is OpenGL.
 * {@link dev.kitsuke.reproduce.Reproducer} runs them and writes {@code figN.json}, the pictures and an
 * {@code index.html} that puts the paper's claim beside our measurement.
 */
package dev.kitsuke.reproduce;
