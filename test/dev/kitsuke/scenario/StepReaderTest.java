package dev.kitsuke.scenario;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import dev.kitsuke.drag.DragMode;
import dev.kitsuke.io.BadInputException;
import java.util.List;
import java.util.OptionalInt;
import org.junit.jupiter.api.Test;

class StepReaderTest {
    private static JsonNode json(String text) throws Exception {
        return new ObjectMapper().readTree(text.replace('\'', '"'));
    }

    @Test
    void readsEveryKindOfStepInOrderScaledToMetres() throws Exception {
        List<Step> steps = StepReader.read(json("{'steps': [{'pin': [[0, 100, 10], [1, 2, 3]]}, {'unpin': [[0, 100, 10]]},"
                + " {'drag': {'from': [0, 110, 14], 'to': [0, 100, 14], 'mode': 'vertex', 'moves': 5}}, {'drag': {'from': [0, 1, 2], 'to': [0, 1, 1]}},"
                + " {'relax': 100}]}"), "s.json", 0.01);
        assertThat(steps).extracting(Step::kind).containsExactly("pin", "unpin", "drag", "drag", "relax");
        assertThat(((Step.Pin) steps.get(0)).points()).containsExactly(0f, 1f, 0.1f, 0.01f, 0.02f, 0.03f);
        Step.Drag d = (Step.Drag) steps.get(2);
        assertThat(d.mode()).isEqualTo(DragMode.VERTEX);
        assertThat(d.moves()).isEqualTo(5);
        assertThat(d.to()).containsExactly(0f, 1f, 0.14f);
        Step.Drag dflt = (Step.Drag) steps.get(3);
        assertThat(dflt.mode()).isEqualTo(DragMode.SURFACE);
        assertThat(dflt.moves()).isEqualTo(StepReader.DEFAULT_MOVES);
        assertThat(((Step.Relax) steps.get(4)).iterations()).isEqualTo(100);
        assertThat(StepReader.read(json("{'version': 1}"), "s.json", 1)).isEmpty();
    }

    @Test
    void readsAWrapStepsStrokePairsScaledToMetres() throws Exception {
        List<Step> steps = StepReader.read(json("{'steps': [{'wrap': {'strokes': [{'cloth': [[0, 130, 10], [0, 100, 12]],"
                + " 'body': [[0, 124, 8], [0, 110, 12], [0, 94, 11]]}], 'relaxIterations': 50}}, {'wrap': {'strokes': ["
                + "{'cloth': [[0, 1, 2], [0, 3, 4]], 'body': [[0, 1, 1], [0, 2, 2]]}, {'cloth': [[1, 1, 2], [1, 3, 4]], 'body': [[1, 1, 1], [1, 2, 2]]}]}}]}"),
                "s.json", 0.01);
        assertThat(steps).extracting(Step::kind).containsExactly("wrap", "wrap");
        Step.Wrap w = (Step.Wrap) steps.get(0);
        assertThat(w.strokes()).hasSize(1);
        assertThat(w.strokes().get(0).cloth()).containsExactly(0f, 1.3f, 0.1f, 0f, 1f, 0.12f);
        assertThat(w.strokes().get(0).body()).hasSize(9);
        assertThat(w.relaxIterations()).isEqualTo(OptionalInt.of(50));
        Step.Wrap dflt = (Step.Wrap) steps.get(1);
        assertThat(dflt.strokes()).hasSize(2);
        assertThat(dflt.relaxIterations()).isEmpty();
    }

    @Test
    void badWrapStepsAreRefusedNamingTheStepStrokeAndField() {
        String pair = "{'cloth': [[0, 1, 0], [0, 2, 0]], 'body': [[0, 1, 0], [0, 2, 0]]}";
        String[][] cases = {
            {"{'steps': [{'wrap': 3}]}", "s.json: steps[0].wrap: must be an object with strokes"},
            {"{'steps': [{'wrap': {}}]}", "s.json: steps[0].wrap.strokes: missing"},
            {"{'steps': [{'wrap': {'strokes': []}}]}", "s.json: steps[0].wrap.strokes: needs at least one stroke pair"},
            {"{'steps': [{'wrap': {'strokes': [" + pair + "], 'edgeLength': 0.01}}]}", "s.json: steps[0].wrap.edgeLength: unknown field (known: relaxIterations, strokes)"},
            {"{'steps': [{'wrap': {'strokes': [" + pair + ", {'cloth': [[0, 1, 0], [0, 2, 0]], 'body': [[0, 1, 0], [0, 2, 0]], 'piece': 'front'}]}}]}",
                "s.json: steps[0].wrap.strokes[1].piece: unknown field (known: body, cloth)"},
            {"{'steps': [{'relax': 1}, {'wrap': {'strokes': [{'cloth': [[0, 1, 0]], 'body': [[0, 1, 0], [0, 2, 0]]}]}}]}",
                "s.json: steps[1].wrap.strokes[0].cloth: needs at least 2 points, has 1"},
            {"{'steps': [{'wrap': {'strokes': [{'cloth': [[0, 1, 0], [0, 2, 0]]}]}}]}", "s.json: steps[0].wrap.strokes[0].body: missing"},
            {"{'steps': [{'wrap': {'strokes': [{'cloth': [[0, 1, 0], [0, 2, 0]], 'body': [[0, 1, 0], [0, 2]]}]}}]}",
                "s.json: steps[0].wrap.strokes[0].body[1]: needs 3 numbers [x, y, z]"},
            {"{'steps': [{'wrap': {'strokes': ['x']}}]}", "s.json: steps[0].wrap.strokes[0]: must be an object with cloth and body"},
            {"{'steps': [{'wrap': {'strokes': [" + pair + "], 'relaxIterations': -3}}]}", "s.json: steps[0].wrap.relaxIterations: must be a whole number 0..100000"},
        };
        for (String[] c : cases) {
            assertThatThrownBy(() -> StepReader.read(json(c[0]), "s.json", 1)).as(c[0])
                    .isInstanceOf(BadInputException.class).hasMessageStartingWith(c[1]);
        }
    }

    @Test
    void badStepsAreRefusedNamingTheFileAndTheField() {
        String[][] cases = {
            {"{'steps': {}}", "s.json: steps: must be an array of steps"},
            {"{'steps': [{'pin': [[0, 1]]}]}", "s.json: steps[0].pin[0]: needs 3 numbers [x, y, z]"},
            {"{'steps': [{'fold': 1}]}", "s.json: steps[0].fold: unknown step"},
            {"{'steps': [{'relax': 5}, {'relax': -1}]}", "s.json: steps[1].relax: must be a whole number 0..100000"},
            {"{'steps': [{'drag': {'from': [0, 1, 0], 'to': [0, 1, 0], 'mode': 'fly'}}]}", "s.json: steps[0].drag.mode: 'fly' is not one of surface, cloth, vertex, rigid"},
            {"{'steps': [{'drag': {'from': [0, 1, 0], 'to': [0, 1, 0], 'moves': 0}}]}", "s.json: steps[0].drag.moves: must be a whole number 1..10000"},
            {"{'steps': [{'drag': {'to': [0, 1, 0]}}]}", "s.json: steps[0].drag.from: missing"},
            {"{'steps': [{'drag': {'from': [0, 1, 0], 'to': [0, 1, 0], 'speed': 2}}]}", "s.json: steps[0].drag.speed: unknown field"},
            {"{'steps': [{'pin': [[0, 1, 'a']]}]}", "s.json: steps[0].pin[0][2]: 'a' is not a number"},
            {"{'steps': [{'pin': [[0, 1, 1e999]]}]}", "s.json: steps[0].pin[0][2]: is too large"},
            {"{'steps': [{'pin': []}]}", "s.json: steps[0].pin: needs at least one point [[x, y, z], ...], has none"},
            {"{'steps': [{'unpin': 3}]}", "s.json: steps[0].unpin: needs an array of points"},
            {"{'steps': [{'pin': [[0, 1, 0]], 'relax': 3}]}", "s.json: steps[0]: must be an object with one of pin, unpin, drag, relax, wrap"
                    + " (it has 2: pin, relax; give each a step of its own)"},
            {"{'steps': [{'drag': {'from': [0, 1], 'mode': 'fly'}}]}", "s.json: steps[0].drag.from: needs 3 numbers [x, y, z]"},
        };
        for (String[] c : cases) {
            assertThatThrownBy(() -> StepReader.read(json(c[0]), "s.json", 1)).as(c[0])
                    .isInstanceOf(BadInputException.class).hasMessageStartingWith(c[1]);
        }
    }
}
