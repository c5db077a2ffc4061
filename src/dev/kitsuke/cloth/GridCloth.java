package dev.kitsuke.cloth;

import dev.kitsuke.mesh.TriMesh;
import org.locationtech.jts.algorithm.ConvexHull;
import org.locationtech.jts.geom.Coordinate;
import org.locationtech.jts.geom.Geometry;
import org.locationtech.jts.geom.GeometryFactory;
import org.locationtech.jts.geom.Point;

/**
 * A cloth made from a regular rest grid: a flat sheet, or a tube whose two side edges are welded
 * (a seam: the welded vertices keep a different rest point in the first and the last column). Used by
 * tests, benchmarks and demonstrations; rest coordinates in metres, quads split along the same diagonal.
 *
 * @param model the cloth
 * @param pos   #V*3 the grid's starting positions (the rest shape laid out in 3D)
 */
public record GridCloth(ClothModel model, float[] pos) {
    /**
     * A vertical sheet in the plane z = oz, front toward +Z, lower left corner at (ox, oy).
     *
     * @param nu      vertices along x (at least 2)
     * @param nv      vertices along y (at least 2)
     * @param spacing rest distance between neighbours, metres
     * @param ox      lower left corner x
     * @param oy      lower left corner y
     * @param oz      plane z
     * @return the sheet; vertex (i, j) has index j*nu + i
     */
    public static GridCloth sheet(int nu, int nv, float spacing, float ox, float oy, float oz) {
        if (nu < 2 || nv < 2) throw new IllegalArgumentException("a sheet needs at least 2x2 vertices");
        float[] pos = new float[nu * nv * 3];
        for (int j = 0; j < nv; j++) {
            for (int i = 0; i < nu; i++) {
                int v = 3 * (j * nu + i);
                pos[v] = ox + i * spacing;
                pos[v + 1] = oy + j * spacing;
                pos[v + 2] = oz;
            }
        }
        return new GridCloth(grid(nu, nv, nu - 1, spacing, spacing), pos);
    }

    /**
     * A tube around the vertical axis through (cx, cz), from y = y0 up to y0 + height, front outward;
     * its rest shape is the flat rectangle of width 2·pi·restRadius, so restRadius above radius starts
     * it compressed and below it stretched.
     *
     * @param around     vertices around (at least 3)
     * @param rows       vertex rows (at least 2)
     * @param radius     radius of the starting circle
     * @param restRadius radius whose circumference is the rest width
     * @param height     rest height, metres
     * @param cx         axis x
     * @param y0         bottom y
     * @param cz         axis z
     * @return the tube; vertex (i, j) has index j*around + i, angle 2·pi·i/around from +Z toward +X
     */
    public static GridCloth tube(int around, int rows, float radius, float restRadius, float height, float cx, float y0, float cz) {
        if (around < 3 || rows < 2) throw new IllegalArgumentException("a tube needs at least 3 vertices around and 2 rows");
        float[] pos = new float[around * rows * 3];
        float dv = height / (rows - 1);
        for (int j = 0; j < rows; j++) {
            for (int i = 0; i < around; i++) {
                double a = 2 * Math.PI * i / around;
                int v = 3 * (j * around + i);
                pos[v] = (float) (cx + radius * Math.sin(a));
                pos[v + 1] = y0 + j * dv;
                pos[v + 2] = (float) (cz + radius * Math.cos(a));
            }
        }
        return new GridCloth(grid(around, rows, around, (float) (2 * Math.PI * restRadius / around), dv), pos);
    }

    /** Half-width (metres) of the slab around the body's vertical centre line that counts as the trunk. */
    public static final float TRUNK_HALF_WIDTH = 0.2f;

    /**
     * A tube fitted around a horizontal band of a standing body: the band's vertices within
     * {@link #TRUNK_HALF_WIDTH} of the vertical centre line of the body's bounds (the trunk of a human in
     * A- or T-pose; the arms lie farther out) are projected onto the ground plane, and the tube is
     * centred on their convex hull (JTS) with a rest circumference of {@code ease} times its perimeter.
     *
     * @param body       the body mesh, metres, +Y up
     * @param y0         bottom of the band
     * @param y1         top of the band
     * @param around     vertices around
     * @param rows       vertex rows
     * @param ease       rest circumference over the band's hull perimeter (above 1: loose)
     * @param startScale starting radius over rest radius (below 1: the tube starts stretched inward, into the body)
     * @return the tube
     * @throws IllegalArgumentException when the band holds fewer than 3 trunk vertices
     */
    public static GridCloth aroundBand(TriMesh body, float y0, float y1, int around, int rows, float ease, float startScale) {
        float[] b = body.bounds(new float[6]);
        float midX = 0.5f * (b[0] + b[3]);
        GeometryFactory gf = new GeometryFactory();
        java.util.List<Coordinate> pts = new java.util.ArrayList<>();
        for (int i = 0; i < body.pos.length; i += 3) {
            float x = body.pos[i], y = body.pos[i + 1], z = body.pos[i + 2];
            if (y >= y0 && y <= y1 && Math.abs(x - midX) <= TRUNK_HALF_WIDTH) pts.add(new Coordinate(x, z));
        }
        if (pts.size() < 3) throw new IllegalArgumentException("the band y = " + y0 + ".." + y1 + " holds " + pts.size() + " trunk vertices");
        Geometry hull = new ConvexHull(pts.toArray(new Coordinate[0]), gf).getConvexHull();
        Point c = hull.getCentroid();
        double restRadius = ease * hull.getLength() / (2 * Math.PI);
        return tube(around, rows, (float) (startScale * restRadius), (float) restRadius, y1 - y0, (float) c.getX(), y0, (float) c.getY());
    }

    /** Grid triangles over nu columns of vertices with `cells` quads per row; column nu wraps to 0. */
    private static ClothModel grid(int nu, int nv, int cells, float du, float dv) {
        int[] tri = new int[cells * (nv - 1) * 6];
        float[] uv = new float[tri.length * 2];
        int f = 0;
        for (int j = 0; j < nv - 1; j++) {
            for (int i = 0; i < cells; i++) {
                int i1 = (i + 1) % nu;
                int a = j * nu + i, b = j * nu + i1, c = (j + 1) * nu + i1, d = (j + 1) * nu + i;
                float u0 = i * du, u1 = (i + 1) * du, v0 = j * dv, v1 = (j + 1) * dv;
                f = corner(tri, uv, f, a, u0, v0, b, u1, v0, c, u1, v1);
                f = corner(tri, uv, f, a, u0, v0, c, u1, v1, d, u0, v1);
            }
        }
        return ClothModel.builder().triangles(tri).restCorners(uv).vertexCount(nu * nv).build();
    }

    private static int corner(int[] tri, float[] uv, int f, int a, float ua, float va, int b, float ub, float vb, int c, float uc, float vc) {
        tri[3 * f] = a;
        tri[3 * f + 1] = b;
        tri[3 * f + 2] = c;
        float[] r = {ua, va, ub, vb, uc, vc};
        System.arraycopy(r, 0, uv, 6 * f, 6);
        return f + 1;
    }
}
