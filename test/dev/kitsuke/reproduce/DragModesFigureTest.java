package dev.kitsuke.reproduce;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Fig. 5: vertex, rigid and surface drags compared. */
class DragModesFigureTest {
    @Test
    void theSurfaceDragCarriesTheBackAlongWithoutPushingTheClothIntoTheBodyAsTheRigidDragDoes() throws Exception {
        FigureReport r = new DragModesFigure().run(QuickLab.get());
        assertThat(r.number("surfaceBackMeanDisplacement")).isGreaterThan(5 * r.number("vertexBackMeanDisplacement"));
        // the rigid drag carries the back the whole way, less what collision and the spring-back at mouse-up take back
        assertThat(r.number("rigidBackMeanDisplacement")).isGreaterThan(0.7 * DragModesFigure.DROP);
        assertThat(r.number("surfaceMeanDisplacement")).isGreaterThan(5 * r.number("vertexMeanDisplacement"));
        assertThat(r.number("rigidPropagatedInsideVertices")).isGreaterThan(2 * r.number("surfacePropagatedInsideVertices"));
        assertThat(r.asPaper()).isTrue();
    }
}
