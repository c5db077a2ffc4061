package dev.kitsuke.ui;

import java.awt.event.ActionEvent;
import java.util.function.Consumer;
import javax.swing.AbstractAction;
import javax.swing.AbstractButton;
import javax.swing.KeyStroke;

/**
 * An on/off action that a menu check box and a tool bar toggle button share: both show its state
 * ({@link #SELECTED_KEY}), and a key bound to it flips it.
 */
final class ToggleAction extends AbstractAction {
    private static final long serialVersionUID = 1L;

    private final transient Consumer<Boolean> set;

    /**
     * @param name what it shows
     * @param tip  its tooltip (say the shortcut)
     * @param key  its accelerator, or null
     * @param set  told the new state
     */
    ToggleAction(String name, String tip, KeyStroke key, Consumer<Boolean> set) {
        super(name);
        this.set = set;
        putValue(SHORT_DESCRIPTION, tip);
        putValue(SELECTED_KEY, false);
        if (key != null) putValue(ACCELERATOR_KEY, key);
    }

    /** @return whether it is on */
    boolean isOn() {
        return Boolean.TRUE.equals(getValue(SELECTED_KEY));
    }

    /**
     * Turns it on or off, as a click would.
     *
     * @param on the new state
     */
    void setOn(boolean on) {
        putValue(SELECTED_KEY, on);
        set.accept(on);
    }

    @Override
    public void actionPerformed(ActionEvent e) {
        // a button has already flipped its state; a key binding has not
        setOn(e.getSource() instanceof AbstractButton b ? b.isSelected() : !isOn());
    }
}
