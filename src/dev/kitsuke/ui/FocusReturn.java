package dev.kitsuke.ui;

import java.awt.AWTEvent;
import java.awt.Component;
import java.awt.Dialog;
import java.awt.Toolkit;
import java.awt.Window;
import java.awt.event.AWTEventListener;
import java.awt.event.WindowEvent;
import javax.swing.SwingUtilities;

/**
 * Gives the keyboard focus back to a window when a dialog it owns closes (Save As, Open, Rename,
 * Import, a message), to the component that had it before. A window manager does this; without one
 * (an X server such as Xvfb, a kiosk) the owner stays unfocused and its key shortcuts do nothing
 * until the user clicks in it. Event thread.
 */
final class FocusReturn implements AWTEventListener {
    private final Window owner;

    private FocusReturn(Window owner) {
        this.owner = owner;
    }

    /**
     * @param owner the window to give the focus back to
     * @return the listener, to {@link #uninstall} when the window closes
     */
    static FocusReturn install(Window owner) {
        FocusReturn r = new FocusReturn(owner);
        Toolkit.getDefaultToolkit().addAWTEventListener(r, AWTEvent.WINDOW_EVENT_MASK);
        return r;
    }

    /** Stops listening. */
    void uninstall() {
        Toolkit.getDefaultToolkit().removeAWTEventListener(this);
    }

    @Override
    public void eventDispatched(AWTEvent e) {
        if (e.getID() != WindowEvent.WINDOW_CLOSED || !(e.getSource() instanceof Dialog d) || d.getOwner() != owner) return;
        // after the close has run its course: a window manager may have given the focus back meanwhile
        SwingUtilities.invokeLater(() -> {
            if (!owner.isShowing() || owner.isFocused() || ownedShowing()) return;
            Component c = owner.getMostRecentFocusOwner();
            if (c != null) c.requestFocus();
            else owner.requestFocus();
        });
    }

    /** @return whether another dialog of the owner is showing (it keeps the focus) */
    private boolean ownedShowing() {
        for (Window w : owner.getOwnedWindows()) if (w instanceof Dialog && w.isShowing()) return true;
        return false;
    }
}
