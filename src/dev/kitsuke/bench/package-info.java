/**
 * JMH benchmarks, shipped in the jar: run them with
 * {@code java -cp target/kitsuke.jar org.openjdk.jmh.Main NAME}.
 */
package dev.kitsuke.bench;
