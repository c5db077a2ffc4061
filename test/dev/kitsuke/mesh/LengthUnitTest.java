package dev.kitsuke.mesh;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import dev.kitsuke.io.BadInputException;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

class LengthUnitTest {
    /** A thin box standing {@code h} tall. */
    private static TriMesh standing(float h) {
        float[] pos = {0, 0, 0, 0.3f * h / 1.7f, 0, 0, 0, h, 0, 0, 0, 0.2f * h / 1.7f};
        return new TriMesh(pos, new int[] {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3});
    }

    @ParameterizedTest
    @CsvSource({"1.7, M", "2.2, M", "1.0, M", "17, DM", "170, CM", "1700, MM", "165.3, CM", "0.17, M", "12000, MM"})
    void detectsTheUnitFromTheHeight(float h, LengthUnit expected) {
        assertThat(LengthUnit.detect(standing(h))).isEqualTo(expected);
    }

    @Test
    void parsesSymbolsAndNamesTheFaultyOne() {
        assertThat(LengthUnit.parse("cm", "--units")).isEqualTo(LengthUnit.CM);
        assertThat(LengthUnit.parse(" AUTO ", "--units")).isEqualTo(LengthUnit.AUTO);
        assertThat(LengthUnit.MM.metres()).isEqualTo(0.001);
        assertThatThrownBy(() -> LengthUnit.parse("inch", "--units")).isInstanceOf(BadInputException.class)
                .hasMessage("--units: unknown length unit 'inch' (use m, dm, cm, mm or auto)");
    }

    @Test
    void heightIsTheLargestExtent() {
        assertThat(LengthUnit.height(standing(1.5f))).isEqualTo(1.5, org.assertj.core.api.Assertions.within(1e-6));
    }
}
