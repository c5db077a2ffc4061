package dev.kitsuke.ui.editor;

import dev.kitsuke.pattern.Pattern;
import java.awt.event.FocusAdapter;
import java.awt.event.FocusEvent;
import java.awt.event.InputEvent;
import java.awt.event.KeyAdapter;
import java.awt.event.KeyEvent;
import java.text.NumberFormat;
import java.text.ParsePosition;
import java.util.Locale;
import java.util.function.Consumer;
import java.util.function.DoubleConsumer;
import java.util.function.Supplier;
import javax.swing.JFormattedTextField;
import javax.swing.JSpinner;
import javax.swing.KeyStroke;
import javax.swing.SpinnerNumberModel;
import javax.swing.SwingUtilities;

/**
 * The editor's cloth edge length field, centimetres: a value typed outside the range is not taken (the
 * field goes back to the value before, on Enter as when it loses the focus), and the refusal says the range.
 */
final class EdgeLengthField {
    /** Shortest edge length the field takes, cm. */
    static final double MIN_CM = 0.2;
    /** Longest edge length the field takes, cm. */
    static final double MAX_CM = 10.0;
    /** Client property set while {@link #show} sets the value. */
    private static final String SHOWING = "kitsuke.edgeLength.showing";

    private EdgeLengthField() {
    }

    /**
     * The field of the editor's edge length: it sets the overlay's, and shows the overlay's whenever that
     * is set elsewhere (a project opened), so the field always says what a wrap will use.
     *
     * @param overlay the editor's mesh overlay, which holds the edge length
     * @param pattern the editor's pattern, meshed again at a new edge length when the wireframe is shown
     * @param refuse  told why a typed value was not taken, one line
     * @return the spinner
     */
    static JSpinner create(MeshOverlay overlay, Supplier<Pattern> pattern, Consumer<String> refuse) {
        JSpinner edge = create(overlay.edgeLength(), m -> overlay.setEdgeLength(m, pattern.get()), refuse);
        overlay.onEdgeLength(m -> show(edge, m));
        return edge;
    }

    /**
     * @param metres  the edge length shown first
     * @param changed told the new edge length, metres, when the user changes it
     * @param refuse  told why a typed value was not taken, one line
     * @return the spinner
     */
    static JSpinner create(double metres, DoubleConsumer changed, Consumer<String> refuse) {
        JSpinner edge = new JSpinner(new SpinnerNumberModel(metres * 100, MIN_CM, MAX_CM, 0.1));
        edge.setEditor(new JSpinner.NumberEditor(edge, "0.0"));
        edge.setToolTipText(String.format(Locale.ROOT, "<html><b>Mesh edge length</b><br>Target triangle edge length of the cloth mesh, "
                + "%.1f to %.0f cm (default 1 cm).</html>", MIN_CM, MAX_CM));
        edge.setMaximumSize(edge.getPreferredSize());
        edge.addChangeListener(e -> {
            // a value shown by show() is the editor's already: passed back through centimetres it could differ in its last bit
            if (edge.getClientProperty(SHOWING) == null) changed.accept(((Number) edge.getValue()).doubleValue() / 100);
        });
        JFormattedTextField text = ((JSpinner.DefaultEditor) edge.getEditor()).getTextField();
        // a text field turns its writing direction on Ctrl+Shift+O, which is the window's Open: the window's wins
        text.getInputMap().put(KeyStroke.getKeyStroke(KeyEvent.VK_O, InputEvent.CTRL_DOWN_MASK | InputEvent.SHIFT_DOWN_MASK), "none");
        // key and focus listeners run before the field's own Enter and focus-lost handling: the text is still as typed
        Runnable check = () -> {
            String why = refusal(text.getText(), ((JSpinner.NumberEditor) edge.getEditor()).getFormat(), ((Number) edge.getValue()).doubleValue());
            if (why == null) return;
            refuse.accept(why);
            // after the field's own Enter handling, which leaves a refused text standing: show what was kept
            SwingUtilities.invokeLater(() -> text.setValue(edge.getValue()));
        };
        text.addKeyListener(new KeyAdapter() {
            @Override
            public void keyPressed(KeyEvent e) {
                if (e.getKeyCode() == KeyEvent.VK_ENTER) check.run();
            }
        });
        text.addFocusListener(new FocusAdapter() {
            @Override
            public void focusLost(FocusEvent e) {
                if (!e.isTemporary()) check.run();
            }
        });
        return edge;
    }

    /**
     * Shows an edge length set elsewhere, without telling it back as a change.
     *
     * @param edge   the field
     * @param metres the edge length
     */
    private static void show(JSpinner edge, double metres) {
        edge.putClientProperty(SHOWING, Boolean.TRUE);
        try {
            edge.setValue(metres * 100);
        } finally {
            edge.putClientProperty(SHOWING, null);
        }
    }

    /**
     * @param typed  what the field holds
     * @param format the field's number format (the user's decimal separator)
     * @param kept   the value it goes back to, cm
     * @return why the typed text is not taken, or null when it is a length in range or the value kept
     */
    static String refusal(String typed, NumberFormat format, double kept) {
        String t = typed.trim();
        // the value kept, as the field shows it: nothing typed to refuse (a project's length past the field's range)
        if (t.equals(format.format(kept))) return null;
        ParsePosition at = new ParsePosition(0);
        Number n = format.parse(t, at);
        double v = n == null || at.getIndex() != t.length() ? Double.NaN : n.doubleValue();
        if (Double.isNaN(v)) {
            return String.format(Locale.ROOT, "Edge length must be a number, %.1f to %.0f cm; kept %.1f cm", MIN_CM, MAX_CM, kept);
        }
        if (v >= MIN_CM && v <= MAX_CM) return null;
        // short: the pane is narrow, and the typed value is still in the field beside
        return String.format(Locale.ROOT, "Edge length must be %.1f to %.0f cm; kept %.1f cm", MIN_CM, MAX_CM, kept);
    }
}
