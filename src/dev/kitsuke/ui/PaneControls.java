package dev.kitsuke.ui;

import dev.kitsuke.ui.editor.PaneKeys;
import java.awt.event.ActionEvent;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.JButton;
import javax.swing.JComponent;
import javax.swing.JToggleButton;
import javax.swing.KeyStroke;

/** Makes the left pane's actions, tool bar buttons and key bindings. */
final class PaneControls {
    private PaneControls() {
    }

    /**
     * @param name its name
     * @param tip  its tooltip (say the shortcut)
     * @param key  its accelerator, or null
     * @param run  what it does (only while it is enabled)
     * @return the action
     */
    static Action action(String name, String tip, KeyStroke key, Runnable run) {
        Action a = new AbstractAction(name) {
            private static final long serialVersionUID = 1L;

            @Override
            public void actionPerformed(ActionEvent e) {
                if (isEnabled()) run.run();
            }
        };
        a.putValue(Action.SHORT_DESCRIPTION, tip);
        if (key != null) a.putValue(Action.ACCELERATOR_KEY, key);
        return a;
    }

    /**
     * A tool bar toggle, with a shorter label than the menu's when given (the pane is narrow).
     *
     * @param a     its action
     * @param label its text, or null for the action's name
     * @return the button, not focusable (keys stay with the view)
     */
    static JToggleButton toggleButton(Action a, String label) {
        JToggleButton b = new JToggleButton(a);
        b.setFocusable(false);
        if (label != null) b.setText(label);
        return b;
    }

    /**
     * @param a     its action
     * @param label its text, or null for the action's name
     * @return a tool bar button, not focusable
     */
    static JButton button(Action a, String label) {
        JButton b = new JButton(a);
        b.setFocusable(false);
        if (label != null) b.setText(label);
        return b;
    }

    /**
     * Binds a key while focus is inside a component (its menu item shows it).
     *
     * @param c    the component
     * @param key  the key
     * @param name the binding's name
     * @param a    what it does
     */
    static void bind(JComponent c, KeyStroke key, String name, Action a) {
        PaneKeys.bind(c, key, name, a);
    }
}
