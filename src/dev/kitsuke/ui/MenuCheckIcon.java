package dev.kitsuke.ui;

import com.formdev.flatlaf.icons.FlatCheckBoxMenuItemIcon;
import java.awt.BasicStroke;
import java.awt.Component;
import java.awt.Graphics2D;
import java.awt.geom.RoundRectangle2D;
import javax.swing.UIManager;

/**
 * The menus' check box: a box around FlatLaf's check mark, so that an on/off item (Relax, Strain map, Refine)
 * reads as one while it is off too, where the look and feel alone shows nothing.
 */
final class MenuCheckIcon extends FlatCheckBoxMenuItemIcon {
    /** Makes the menus built from now on use it (after the look and feel is set up). */
    static void install() {
        UIManager.put("CheckBoxMenuItem.checkIcon", new MenuCheckIcon());
    }

    @Override
    protected void paintIcon(Component c, Graphics2D g) {
        g.setColor(UIManager.getColor(c.isEnabled() ? "MenuItem.foreground" : "MenuItem.disabledForeground"));
        g.setStroke(new BasicStroke(1f));
        g.draw(new RoundRectangle2D.Float(0.5f, 0.5f, width - 1f, height - 1f, 4, 4));
        super.paintIcon(c, g);
    }
}
