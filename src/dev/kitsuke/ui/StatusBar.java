package dev.kitsuke.ui;

import java.awt.Color;
import java.awt.Dimension;
import java.awt.FlowLayout;
import javax.swing.BorderFactory;
import javax.swing.JButton;
import javax.swing.JLabel;
import javax.swing.JPanel;
import javax.swing.JProgressBar;
import javax.swing.UIManager;

/**
 * The line at the bottom of the window: a message on the left (what just happened, or what went
 * wrong, in one line), then the garment's quality figures, a progress bar with a Cancel button
 * while a long task runs, and facts about the scene on the right. In a window too narrow for all of
 * them the message takes a row of its own above the rest ({@link StatusLayout}); what is still cut
 * short ends in "…" and its tooltip says it whole. Its height depends on the window's width only.
 */
public final class StatusBar extends JPanel {
    private static final long serialVersionUID = 1L;

    private final JLabel message = new JLabel(" ");
    private final JLabel info = new JLabel(" ");
    private final JLabel garment = new JLabel("");
    private final JProgressBar progress = new JProgressBar(0, 1000);
    private final JButton cancel = new JButton("Cancel");
    private final JPanel busy = new JPanel(new FlowLayout(FlowLayout.RIGHT, 6, 0));
    /** What the garment's figures are (their tooltip, after the figures themselves). */
    private static final String GARMENT_TIP = "The garment's quality, measured by exact checks: vertices inside the body, edges crossing its surface,<br>"
            + "triangles facing the body, vertices that are not numbers, and edge strain |length / rest length - 1|";
    private transient Runnable onCancel;
    private final Color normal;
    /**
     * Colours of errors and warnings: light enough to read on the dark theme's bars (contrast 4.7 and 6.9
     * against its grey; the theme's own error and warning colours, meant for field borders, are 1.4 and 2.8).
     */
    static final Color ERROR = new Color(0xFF8A80), WARNING = new Color(0xFFC66D);
    /** Whether the message is an error or a warning (the next edit makes it stale). */
    private boolean alarm;
    /** Whether the message shown is a hint, which goes with the next edit as an alarm does. */
    private boolean hint;

    /** An empty status bar. */
    public StatusBar() {
        setBorder(BorderFactory.createCompoundBorder(
                BorderFactory.createMatteBorder(1, 0, 0, 0, UIManager.getColor("Separator.foreground")),
                BorderFactory.createEmptyBorder(3, 8, 3, 8)));
        // in a narrow window the message takes a row of its own rather than being squeezed out
        setLayout(new StatusLayout(message, garment, busy, info));
        progress.setStringPainted(true);
        progress.setToolTipText("What the running task is doing and how far it is");
        progress.setPreferredSize(new Dimension(220, progress.getPreferredSize().height));
        cancel.setToolTipText("Stop the running task and keep everything as it was before it (Esc)");
        cancel.addActionListener(e -> cancel());
        busy.setOpaque(false);
        busy.add(progress);
        busy.add(cancel);
        busy.setVisible(false);
        garment.setToolTipText("<html>" + GARMENT_TIP + "</html>");
        // the bar keeps its height whatever figures come: room for figures this wide is kept
        garment.putClientProperty(StatusLayout.SAMPLE, "inside 0000, crossing 0000, flipped 0000, NaN 0, strain max 100.0% mean 10.00%, wrap 10.00 s");
        // a body file's name longer than this is cut short (its tooltip says it whole)
        info.putClientProperty(StatusLayout.SAMPLE, "makehuman-hm08-neutral-quads-subdivided.obj, 1.75 m tall");
        add(message);
        add(garment);
        add(busy);
        add(info);
        normal = message.getForeground();
    }

    /**
     * Shows a progress bar and a Cancel button (a task has started).
     *
     * @param text     what is going on
     * @param onCancel run on the event thread when Cancel is pressed
     */
    public void startProgress(String text, Runnable onCancel) {
        this.onCancel = onCancel;
        progress.setValue(0);
        progress.setString(text);
        cancel.setEnabled(true);
        busy.setVisible(true);
        revalidate();
    }

    /**
     * @param text     what is going on now
     * @param fraction how far it is, in [0, 1]
     */
    public void progress(String text, double fraction) {
        progress.setValue((int) Math.round(1000 * Math.max(0, Math.min(1, fraction))));
        progress.setString(text);
    }

    /** Hides the progress bar (the task is over). */
    public void endProgress() {
        onCancel = null;
        busy.setVisible(false);
        revalidate();
    }

    /** Presses Cancel, when a task is running (what the button and Esc do). */
    public void cancel() {
        if (onCancel == null) return;
        cancel.setEnabled(false);
        progress.setString("cancelling\u2026");
        onCancel.run();
    }

    /** @return whether a progress bar is showing */
    public boolean busy() {
        return busy.isVisible();
    }

    /** @return the progress bar's text */
    public String progressText() {
        return progress.getString();
    }

    /** @param text the garment's quality figures, or empty when there is no garment */
    public void garment(String text) {
        garment(text, true);
    }

    /**
     * @param text the garment's quality figures, or empty when there is no garment
     * @param good whether they meet the quality bars (else they show in the warning colour)
     */
    public void garment(String text, boolean good) {
        garment.setForeground(good ? normal : WARNING);
        garment.setText(text);
        // the figures in full, should the window be too narrow for them
        garment.setToolTipText(text.isEmpty() ? "<html>" + GARMENT_TIP + "</html>" : "<html>" + text + "<br><br>" + GARMENT_TIP + "</html>");
    }

    /** @return whether the garment's figures show as meeting the quality bars */
    public boolean garmentGood() {
        return normal.equals(garment.getForeground());
    }

    /** @return the garment's quality figures shown now (empty without a garment) */
    public String garmentText() {
        return garment.getText();
    }

    /** @param text what happened, one line */
    public void show(String text) {
        say(text, normal, false);
    }

    /** @param text what to do next, one line, until anything is edited (it then no longer holds, as an alarm) */
    public void hint(String text) {
        say(text, normal, false);
        hint = true;
    }

    /** @param text what went wrong, one line (shown in the error colour) */
    public void error(String text) {
        say(text, ERROR, true);
    }

    /** @param text what worked but not well, one line (shown in the warning colour) */
    public void warning(String text) {
        say(text, WARNING, true);
    }

    /** Clears an error, a warning or a hint (something was done since: it no longer describes the scene); a plain message stays. */
    public void clearAlarm() {
        if (alarm || hint) say(" ", normal, false);
    }

    /** @return whether the message shown is an error or a warning */
    public boolean alarmed() {
        return alarm;
    }

    private void say(String text, Color colour, boolean alarm) {
        this.alarm = alarm;
        hint = false;
        message.setForeground(colour != null ? colour : Color.RED);
        message.setText(text);
        // the whole message, should the window be too narrow for it
        message.setToolTipText(tip(text));
    }

    /** Tooltips longer than this many characters wrap at {@link #TIP_WIDTH}. */
    static final int TIP_WRAP = 100;
    /** Width of a long message's tooltip, pixels: a line across the screen could not be read whole either. */
    static final int TIP_WIDTH = 560;

    /**
     * @param text a message
     * @return its tooltip: the message itself, wrapped to {@link #TIP_WIDTH} when long; null for none
     */
    static String tip(String text) {
        if (text.isBlank()) return null;
        if (text.length() <= TIP_WRAP) return text;
        String html = text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;");
        return "<html><body width='" + TIP_WIDTH + "'>" + html + "</body></html>";
    }

    /** @param text facts about the scene (right side) */
    public void info(String text) {
        info(text, null);
    }

    /**
     * @param text    facts about the scene (right side), short: the message beside them needs the room
     * @param details more of them, shown as the tooltip (null for none)
     */
    public void info(String text, String details) {
        info.setText(text);
        info.setToolTipText(details != null ? details : text.isBlank() ? null : text);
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
