/**
 * JMH benchmarks shipped in the jar, and the table of named figures derived from their scores
 * ({@link dev.kitsuke.bench.BenchFigures}). {@code kitsuke bench [--quick]} runs them all; one runs alone
 * with {@code java -cp target/kitsuke.jar org.openjdk.jmh.Main NAME}.
 */
package dev.kitsuke.bench;
