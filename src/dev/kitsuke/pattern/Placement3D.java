package dev.kitsuke.pattern;

/**
 * Where a piece sits in 3D before dressing, as pattern tools that place panels around a body give it
 * (GarmentCode): a point {@code p = (u, v, 0)} of the piece's frame goes to {@code R p + t}, with
 * {@code R} the rotation by the Euler angles {@code rx, ry, rz} (degrees) applied about the fixed axes
 * x, then y, then z ({@code R = Rz Ry Rx}). Metres.
 *
 * @param tx translation x
 * @param ty translation y
 * @param tz translation z
 * @param rx rotation about x, degrees
 * @param ry rotation about y, degrees
 * @param rz rotation about z, degrees
 */
public record Placement3D(double tx, double ty, double tz, double rx, double ry, double rz) {
    /**
     * Maps a piece-frame point to 3D.
     *
     * @param u    piece x
     * @param v    piece y
     * @param dest 3 doubles, receives xyz
     * @return dest
     */
    public double[] apply(double u, double v, double[] dest) {
        double ax = Math.toRadians(rx), ay = Math.toRadians(ry), az = Math.toRadians(rz);
        // Rx
        double x = u, y = v * Math.cos(ax), z = v * Math.sin(ax);
        // Ry
        double x2 = x * Math.cos(ay) + z * Math.sin(ay), z2 = -x * Math.sin(ay) + z * Math.cos(ay);
        // Rz
        double x3 = x2 * Math.cos(az) - y * Math.sin(az), y3 = x2 * Math.sin(az) + y * Math.cos(az);
        dest[0] = x3 + tx;
        dest[1] = y3 + ty;
        dest[2] = z2 + tz;
        return dest;
    }
}
