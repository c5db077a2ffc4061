package dev.kitsuke.ui.editor;

import static org.assertj.core.api.Assertions.assertThat;

import java.text.DecimalFormat;
import java.text.DecimalFormatSymbols;
import dev.kitsuke.pattern.DefaultScene;
import dev.kitsuke.pattern.Pattern;
import dev.kitsuke.pattern.PatternMesher;
import dev.kitsuke.ui.Edt;
import java.awt.event.KeyEvent;
import java.awt.event.KeyListener;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import javax.swing.JFormattedTextField;
import javax.swing.JSpinner;
import org.junit.jupiter.api.Test;

/** A value typed outside the edge length's range is refused with the range, not silently put back. */
class EdgeLengthFieldTest {
    private static final DecimalFormat ROOT = new DecimalFormat("0.0", DecimalFormatSymbols.getInstance(Locale.ROOT));

    @Test
    void outOfRangeOrNotANumberSaysTheRangeAndWhatIsKept() {
        assertThat(EdgeLengthField.refusal("0.01", ROOT, 1.0)).isEqualTo("Edge length must be 0.2 to 10 cm; kept 1.0 cm");
        assertThat(EdgeLengthField.refusal("25", ROOT, 2.5)).isEqualTo("Edge length must be 0.2 to 10 cm; kept 2.5 cm");
        assertThat(EdgeLengthField.refusal("1cm", ROOT, 1.0)).isEqualTo("Edge length must be a number, 0.2 to 10 cm; kept 1.0 cm");
        assertThat(EdgeLengthField.refusal(" 0.2 ", ROOT, 1.0)).isNull();
        assertThat(EdgeLengthField.refusal("10", ROOT, 1.0)).isNull();
        // a project may hold up to 20 cm: shown and left as it is, it is not refused; changed, it is
        assertThat(EdgeLengthField.refusal("15.0", ROOT, 0.15 * 100)).isNull();
        assertThat(EdgeLengthField.refusal("15.5", ROOT, 0.15 * 100)).isEqualTo("Edge length must be 0.2 to 10 cm; kept 15.0 cm");
        // a comma where the user's numbers have one
        DecimalFormat german = new DecimalFormat("0.0", DecimalFormatSymbols.getInstance(Locale.GERMANY));
        assertThat(EdgeLengthField.refusal("0,5", german, 1.0)).isNull();
    }

    @Test
    void theFieldSetsTheEditorsEdgeLengthAndShowsOneSetElsewhere() throws Exception {
        Pattern p = DefaultScene.create().pattern();
        double[] after = Edt.call(() -> {
            MeshOverlay overlay = new MeshOverlay(s -> { }, () -> { });
            JSpinner edge = EdgeLengthField.create(overlay, () -> p, s -> { });
            double[] seen = new double[4];
            seen[0] = ((Number) edge.getValue()).doubleValue();
            // set elsewhere (a project opened): the field follows, and its centimetres do not come back changed
            overlay.setEdgeLength(0.007, p);
            seen[1] = ((Number) edge.getValue()).doubleValue();
            seen[2] = overlay.edgeLength();
            // the user's change reaches the editor
            edge.setValue(2.5);
            seen[3] = overlay.edgeLength();
            return seen;
        });
        assertThat(after[0]).isEqualTo(PatternMesher.DEFAULT_EDGE_LENGTH * 100);
        assertThat(after[1]).isCloseTo(0.7, org.assertj.core.data.Offset.offset(1e-12));
        assertThat(after[2]).isEqualTo(0.007);
        assertThat(after[3]).isEqualTo(0.025);
    }

    @Test
    void afterARefusalOnEnterTheFieldShowsTheValueKept() throws Exception {
        List<String> refused = new ArrayList<>();
        JFormattedTextField text = Edt.call(() -> {
            JSpinner edge = EdgeLengthField.create(0.01, m -> { }, refused::add);
            JFormattedTextField t = ((JSpinner.DefaultEditor) edge.getEditor()).getTextField();
            t.setText("0.1");
            KeyEvent enter = new KeyEvent(t, KeyEvent.KEY_PRESSED, 0, 0, KeyEvent.VK_ENTER, '\n');
            for (KeyListener l : t.getKeyListeners()) l.keyPressed(enter);
            return t;
        });
        // the field puts the kept value back after its own Enter handling
        assertThat(Edt.call(() -> text.getText())).isEqualTo(new DecimalFormat("0.0").format(1.0));
        assertThat(refused).hasSize(1);
        assertThat(refused.get(0)).endsWith("kept 1.0 cm");
    }

    @Test
    void ctrlShiftOInTheFieldIsLeftToTheWindowsOpen() throws Exception {
        javax.swing.KeyStroke open = javax.swing.KeyStroke.getKeyStroke(KeyEvent.VK_O, java.awt.event.InputEvent.CTRL_DOWN_MASK | java.awt.event.InputEvent.SHIFT_DOWN_MASK);
        Object bound = Edt.call(() -> {
            JFormattedTextField t = ((JSpinner.DefaultEditor) EdgeLengthField.create(0.01, m -> { }, s -> { }).getEditor()).getTextField();
            // a text field's own keys come first; unbound there, the key goes on to the menu bar's accelerator
            return t.getInputMap(javax.swing.JComponent.WHEN_FOCUSED).get(open);
        });
        assertThat(bound).isEqualTo("none");
        Object plain = Edt.call(() -> new JFormattedTextField().getInputMap(javax.swing.JComponent.WHEN_FOCUSED).get(open));
        assertThat(plain).as("a plain text field takes the key itself").isNotNull().isNotEqualTo("none");
    }
}
