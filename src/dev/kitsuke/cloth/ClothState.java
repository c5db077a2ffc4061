package dev.kitsuke.cloth;

import java.util.Arrays;

/**
 * The mutable part of a cloth: positions, what each vertex tracks on the body, pins and contacts.
 * Undo snapshots are {@link #copy()}s. All arrays are indexed by the vertices of one {@link ClothModel}.
 * <ul>
 * <li>{@code pos}: #V*3 packed xyz, metres</li>
 * <li>{@code bodyTri}: #V tracked body triangle (-1 until tracked)</li>
 * <li>{@code closest}: #V*3 tracked nearest body point</li>
 * <li>{@code normal}: #V*3 outward unit pseudo-normal of the body at the tracked point</li>
 * <li>{@code trackedAt}: #V*3 where the vertex was when its nearest point was last found (the body is at
 *     least |trackedAt - closest| - |pos - trackedAt| away, which lets far vertices skip tracking)</li>
 * <li>{@code pinned}: #V whether the vertex is held still</li>
 * <li>{@code contact}: #V whether the vertex touched the body at the last collision step</li>
 * </ul>
 */
public final class ClothState {
    /** #V*3 packed xyz. */
    public final float[] pos;
    /** #V tracked body triangle, -1 until tracked. */
    public final int[] bodyTri;
    /** #V*3 tracked nearest body point. */
    public final float[] closest;
    /** #V*3 outward body normal at the tracked point. */
    public final float[] normal;
    /** #V*3 the positions the tracked points were found for. */
    public final float[] trackedAt;
    /** #V pins. */
    public final boolean[] pinned;
    /** #V contact with the body at the last collision step. */
    public final boolean[] contact;
    private boolean tracked;

    /**
     * A state with all vertices at the origin, untracked, unpinned.
     *
     * @param vertexCount #V
     */
    public ClothState(int vertexCount) {
        pos = new float[vertexCount * 3];
        bodyTri = new int[vertexCount];
        Arrays.fill(bodyTri, -1);
        closest = new float[vertexCount * 3];
        normal = new float[vertexCount * 3];
        trackedAt = new float[vertexCount * 3];
        pinned = new boolean[vertexCount];
        contact = new boolean[vertexCount];
    }

    /**
     * A state for a model at the given positions (copied).
     *
     * @param model the model
     * @param pos   #V*3 packed xyz
     * @return the state, untracked and unpinned
     */
    public static ClothState of(ClothModel model, float[] pos) {
        if (pos.length != model.vertexCount * 3) throw new IllegalArgumentException("pos length " + pos.length + " is not 3*#V = " + model.vertexCount * 3);
        ClothState s = new ClothState(model.vertexCount);
        System.arraycopy(pos, 0, s.pos, 0, pos.length);
        return s;
    }

    /** @return #V */
    public int vertexCount() {
        return pinned.length;
    }

    /** @return whether the body arrays hold a tracked point for every vertex */
    public boolean tracked() {
        return tracked;
    }

    /**
     * Marks the body arrays as valid for the current positions (right after a tracker init, which also
     * records the positions in {@code trackedAt}) or stale (after positions jumped).
     *
     * @param value whether the tracked points are valid
     */
    public void setTracked(boolean value) {
        tracked = value;
        if (value) System.arraycopy(pos, 0, trackedAt, 0, pos.length);
    }

    /** Marks the body arrays valid with {@code trackedAt} already filled in per vertex (refinement). */
    void markTrackedAsRecorded() {
        tracked = true;
    }

    /** @return a deep copy */
    public ClothState copy() {
        ClothState s = new ClothState(vertexCount());
        s.copyFrom(this);
        return s;
    }

    /**
     * Overwrites this state with another of the same size, without allocating.
     *
     * @param other the state to copy
     */
    public void copyFrom(ClothState other) {
        if (other.vertexCount() != vertexCount()) throw new IllegalArgumentException("vertex counts differ: " + other.vertexCount() + " vs " + vertexCount());
        System.arraycopy(other.pos, 0, pos, 0, pos.length);
        System.arraycopy(other.bodyTri, 0, bodyTri, 0, bodyTri.length);
        System.arraycopy(other.closest, 0, closest, 0, closest.length);
        System.arraycopy(other.normal, 0, normal, 0, normal.length);
        System.arraycopy(other.trackedAt, 0, trackedAt, 0, trackedAt.length);
        System.arraycopy(other.pinned, 0, pinned, 0, pinned.length);
        System.arraycopy(other.contact, 0, contact, 0, contact.length);
        tracked = other.tracked;
    }
}
