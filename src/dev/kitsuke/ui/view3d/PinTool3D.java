package dev.kitsuke.ui.view3d;

import dev.kitsuke.body.Body;
import dev.kitsuke.render.Camera;
import java.awt.event.MouseEvent;
import java.util.function.IntConsumer;
import java.util.function.Supplier;
import org.joml.Vector3f;

/**
 * The pin gesture of the 3D view (PAPER.md Technique 2): a click on the cloth pins the cloth vertex under
 * the cursor, or unpins it when it is pinned (the listener toggles it). A click off the
 * cloth and a drag do nothing.
 */
public final class PinTool3D implements View3DTool {
    private final Body body;
    private final Supplier<StrokeTool3D.Cloth> cloth;
    private final IntConsumer clicked;
    private final Vector3f origin = new Vector3f();
    private final Vector3f dir = new Vector3f();
    private int pressX;
    private int pressY;
    private boolean moved;

    /**
     * @param body    the body (it hides the cloth behind it)
     * @param cloth   the garment now, or null when there is none
     * @param clicked told the cloth vertex clicked
     */
    public PinTool3D(Body body, Supplier<StrokeTool3D.Cloth> cloth, IntConsumer clicked) {
        this.body = body;
        this.cloth = cloth;
        this.clicked = clicked;
    }

    @Override
    public void pressed(MouseEvent e, Camera camera) {
        pressX = e.getX();
        pressY = e.getY();
        moved = false;
    }

    @Override
    public void dragged(MouseEvent e, Camera camera) {
        if (Math.abs(e.getX() - pressX) + Math.abs(e.getY() - pressY) >= 3) moved = true;
    }

    @Override
    public void released(MouseEvent e, Camera camera) {
        if (moved) return;
        StrokeTool3D.Cloth c = cloth.get();
        if (c == null) return;
        camera.ray(e.getX(), e.getY(), origin, dir);
        int v = ClothVertexPick.vertex(c, body, origin.x, origin.y, origin.z, dir.x, dir.y, dir.z);
        if (v >= 0) clicked.accept(v);
    }
}
