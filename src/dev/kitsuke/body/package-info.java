/**
 * The character's body: {@link dev.kitsuke.body.Body} (mesh in metres with a BVH for exact nearest
 * point, ray cast and inside queries), loading with units and extra shells
 * ({@link dev.kitsuke.body.BodyLoader}), Skin-style nearest-point tracking for the cloth
 * ({@link dev.kitsuke.body.SurfaceTracker}), capsule bones ({@link dev.kitsuke.body.BoneSet}) and
 * exact quality checks ({@link dev.kitsuke.body.BodyContacts}). All lengths in metres.
 */
package dev.kitsuke.body;
