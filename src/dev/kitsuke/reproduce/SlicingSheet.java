package dev.kitsuke.reproduce;

import dev.kitsuke.body.Bone;
import dev.kitsuke.cloth.ClothState;
import dev.kitsuke.cloth.GridCloth;

/**
 * A coarse sheet of cloth across a thin body part (Fig. 13): a flat grid whose plane holds the bone's
 * axis, with an even number of vertices across so that the axis runs between two of them. With a
 * spacing wider than the part is thick, every vertex lies outside the body while the edges between the
 * two middle columns pass straight through it: what vertex-level collision cannot see.
 */
final class SlicingSheet {
    private SlicingSheet() {
    }

    /**
     * @param bone    the bone whose limb the sheet cuts
     * @param along   grid vertices along the bone
     * @param across  grid vertices across it (even)
     * @param spacing grid spacing, metres
     * @return the sheet's cloth, and its state at the slicing position
     */
    static Sheet across(Bone bone, int along, int across, float spacing) {
        double ux = bone.bx() - bone.ax(), uy = bone.by() - bone.ay(), uz = bone.bz() - bone.az();
        double ul = Math.sqrt(ux * ux + uy * uy + uz * uz);
        ux /= ul;
        uy /= ul;
        uz /= ul;
        // w: perpendicular to the axis, horizontal unless the bone is vertical; v = u x w spans the sheet with u
        double wx = -uz, wy = 0, wz = ux;
        if (wx * wx + wz * wz < 0.1) {
            wx = 0;
            wy = uz;
            wz = -uy;
        }
        double wl = Math.sqrt(wx * wx + wy * wy + wz * wz);
        wx /= wl;
        wy /= wl;
        wz /= wl;
        double vx = uy * wz - uz * wy, vy = uz * wx - ux * wz, vz = ux * wy - uy * wx;
        double cx = (bone.ax() + bone.bx()) / 2, cy = (bone.ay() + bone.by()) / 2, cz = (bone.az() + bone.bz()) / 2;
        GridCloth g = GridCloth.sheet(across, along, spacing, 0, 0, 0);
        float[] pos = g.pos().clone();
        for (int k = 0; k < across * along; k++) {
            double x = g.pos()[3 * k] - (across - 1) * spacing / 2.0, y = g.pos()[3 * k + 1] - (along - 1) * spacing / 2.0;
            pos[3 * k] = (float) (cx + x * vx + y * ux);
            pos[3 * k + 1] = (float) (cy + x * vy + y * uy);
            pos[3 * k + 2] = (float) (cz + x * vz + y * uz);
        }
        return new Sheet(g, ClothState.of(g.model(), pos));
    }

    /**
     * @param cloth the grid
     * @param state its positions
     */
    record Sheet(GridCloth cloth, ClothState state) {
    }
}
