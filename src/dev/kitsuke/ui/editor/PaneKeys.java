package dev.kitsuke.ui.editor;

import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import javax.swing.Action;
import javax.swing.JCheckBoxMenuItem;
import javax.swing.JComponent;
import javax.swing.JMenuItem;
import javax.swing.KeyStroke;
import javax.swing.text.JTextComponent;

/**
 * The keys a pane binds while the focus is in it: a text field keeps the keys it types, and menu items show
 * them without binding them again for the whole window.
 */
public final class PaneKeys {
    /**
     * The action property that holds the key a pane binds to it (the first one bound), which its menu item
     * shows; the pane, not the menu, handles the key.
     */
    public static final String KEY = "kitsuke.paneKey";
    private static final int COMMAND_MASK = InputEvent.CTRL_DOWN_MASK | InputEvent.ALT_DOWN_MASK | InputEvent.META_DOWN_MASK;

    private PaneKeys() {
    }

    /**
     * @param e a key event on its way to a pane's key bindings
     * @return whether an editable text field has the focus and the key has no Ctrl, Alt or Meta: it is
     *         typing, not a shortcut
     */
    public static boolean typing(KeyEvent e) {
        return e.getComponent() instanceof JTextComponent t && t.isEditable() && (e.getModifiersEx() & COMMAND_MASK) == 0;
    }

    /**
     * Binds a key while the focus is inside a pane, and records it on the action for its menu item (the
     * first key bound to an action is the one shown).
     *
     * @param pane the pane
     * @param key  the key
     * @param name the binding's name
     * @param a    what it does
     */
    public static void bind(JComponent pane, KeyStroke key, String name, Action a) {
        pane.getInputMap(JComponent.WHEN_ANCESTOR_OF_FOCUSED_COMPONENT).put(key, name);
        pane.getActionMap().put(name, a);
        if (a.getValue(KEY) == null) a.putValue(KEY, key);
    }

    /**
     * A menu item for an action: a check box for an on/off one ({@link Action#SELECTED_KEY}), showing its
     * accelerator, or else the key its pane binds, which only that pane handles (from the menu bar it would
     * also fire while the other pane, where the key means something else, has the focus).
     *
     * @param a the action
     * @return the item
     */
    public static JMenuItem item(Action a) {
        KeyStroke paneKey = a.getValue(Action.ACCELERATOR_KEY) == null ? (KeyStroke) a.getValue(KEY) : null;
        JMenuItem item = a.getValue(Action.SELECTED_KEY) != null ? new JCheckBoxMenuItem(a) {
            private static final long serialVersionUID = 1L;

            @Override
            protected boolean processKeyBinding(KeyStroke ks, KeyEvent e, int condition, boolean pressed) {
                return (paneKey == null || condition != WHEN_IN_FOCUSED_WINDOW) && super.processKeyBinding(ks, e, condition, pressed);
            }
        } : new JMenuItem(a) {
            private static final long serialVersionUID = 1L;

            @Override
            protected boolean processKeyBinding(KeyStroke ks, KeyEvent e, int condition, boolean pressed) {
                return (paneKey == null || condition != WHEN_IN_FOCUSED_WINDOW) && super.processKeyBinding(ks, e, condition, pressed);
            }
        };
        if (paneKey != null) item.setAccelerator(paneKey);
        return item;
    }
}
