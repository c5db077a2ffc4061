package dev.kitsuke.ui;

import java.awt.BorderLayout;
import java.awt.Color;
import javax.swing.BorderFactory;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.UIManager;

/**
 * The line at the bottom of the window: a message on the left (what just happened, or what went
 * wrong, in one line) and facts about the scene on the right.
 */
public final class StatusBar extends JPanel {
    private static final long serialVersionUID = 1L;

    private final JLabel message = new JLabel(" ");
    private final JLabel info = new JLabel(" ");
    private final Color normal;

    /** An empty status bar. */
    public StatusBar() {
        super(new BorderLayout(12, 0));
        setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(1, 0, 0, 0, UIManager.getColor("Separator.foreground")),
                BorderFactory.createEmptyBorder(3, 8, 3, 8)));
        add(message, BorderLayout.CENTER);
        add(info, BorderLayout.EAST);
        normal = message.getForeground();
    }

    /** @param text what happened, one line */
    public void show(String text) {
        message.setForeground(normal);
        message.setText(text);
        message.setToolTipText(text);
    }

    /** @param text what went wrong, one line (shown in the error colour) */
    public void error(String text) {
        Color c = UIManager.getColor("Component.error.focusedBorderColor");
        message.setForeground(c != null ? c : Color.RED);
        message.setText(text);
        message.setToolTipText(text);
    }

    /** @param text facts about the scene (right side) */
    public void info(String text) {
        info.setText(text);
    }

    /** @return the scene facts shown now */
    public String infoText() {
        return info.getText();
    }

    /** @return the message shown now */
    public String message() {
        return message.getText();
    }
}
