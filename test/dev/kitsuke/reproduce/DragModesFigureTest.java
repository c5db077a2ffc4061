package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 5: vertex, rigid and surface drags compared. */
class DragModesFigureTest {
    @Test
    void theSurfaceDragCarriesTheBackAlongWithoutPushingTheClothIntoTheBodyAsTheRigidDragDoes() throws Exception {
        FigureReport r = new DragModesFigure().run(QuickLab.get());
        assertThat(r.number("surfaceBackMeanDisplacement")).isGreaterThan(5 * r.number("vertexBackMeanDisplacement"));
        assertThat(r.number("rigidBackMeanDisplacement")).isGreaterThan(0.8 * DragModesFigure.DROP);
        assertThat(r.number("surfaceMeanDisplacement")).isGreaterThan(5 * r.number("vertexMeanDisplacement"));
        assertThat(r.number("rigidPropagatedInsideVertices")).isGreaterThan(2 * r.number("surfacePropagatedInsideVertices"));
        assertThat(r.asPaper()).isTrue();
    }
}
