/**
 * Headless scenarios: the JSON format that names a body, a pattern and stroke pairs
 * ({@link dev.kitsuke.scenario.ScenarioReader}), their runner and the metrics they write.
 */
package dev.kitsuke.scenario;
