package dev.kitsuke.render;

import static org.lwjgl.opengl.GL33C.*;

import dev.kitsuke.mesh.TriMesh;
import java.awt.image.BufferedImage;

/**
 * What the GPU holds of the scene (body, cloth, overlay) and how a frame is drawn. Lives on the GL
 * thread; {@link Renderer} hands it changes there.
 */
final class Scene implements AutoCloseable {
    private static final float OVERLAY_DEPTH_BIAS = 0.004f;

    private final ShaderProgram shaded = new ShaderProgram("mesh");
    private final int shadedView = shaded.uniform("uView");
    private final int shadedProjection = shaded.uniform("uProjection");
    private final int shadedFront = shaded.uniform("uFrontColor");
    private final int shadedBack = shaded.uniform("uBackColor");
    private final int shadedTriangleColors = shaded.uniform("uTriangleColors");
    private final int shadedTriangleColor = shaded.uniform("uTriangleColor");
    private final int shadedAlpha = shaded.uniform("uAlpha");

    private final ShaderProgram flat = new ShaderProgram("flat");
    private final int flatView = flat.uniform("uView");
    private final int flatProjection = flat.uniform("uProjection");
    private final int flatDepthBias = flat.uniform("uDepthBias");
    private final int flatPointSize = flat.uniform("uPointSize");
    private final int flatVertexColors = flat.uniform("uVertexColors");
    private final int flatColor = flat.uniform("uColor");
    private final int flatRoundPoints = flat.uniform("uRoundPoints");

    private final MeshBuffers body = new MeshBuffers(false);
    private boolean hasBody;
    private final MeshBuffers bones = new MeshBuffers(false);
    private boolean hasBones;
    private final MeshBuffers cloth = new MeshBuffers(true);
    private int[] clothTri;
    private float[] clothNormals = new float[0];
    private final int triangleColorBuffer = glGenBuffers();
    private final int triangleColorTexture = glGenTextures();
    private boolean triangleColors;
    private boolean wireframe;

    private final int overlayVao = glGenVertexArrays();
    private final int overlayPositions = glGenBuffers();
    private final int overlayColors = glGenBuffers();
    private Overlay overlay = Overlay.EMPTY;
    private final float[] lineWidthRange = new float[2];

    private final RenderTarget target = new RenderTarget();

    Scene() {
        glBindVertexArray(overlayVao);
        glBindBuffer(GL_ARRAY_BUFFER, overlayPositions);
        glVertexAttribPointer(0, 3, GL_FLOAT, false, 0, 0L);
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, overlayColors);
        // ints 0xAARRGGBB are bytes B, G, R, A in memory: BGRA ordering reads them as RGBA
        glVertexAttribPointer(1, GL_BGRA, GL_UNSIGNED_BYTE, true, 0, 0L);
        glEnableVertexAttribArray(1);
        glBindVertexArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
        // the shader samples the buffer texture even when not using it: give it one texel
        glBindBuffer(GL_TEXTURE_BUFFER, triangleColorBuffer);
        glBufferData(GL_TEXTURE_BUFFER, new int[] {-1}, GL_STATIC_DRAW);
        glBindTexture(GL_TEXTURE_BUFFER, triangleColorTexture);
        glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA8, triangleColorBuffer);
        glBindTexture(GL_TEXTURE_BUFFER, 0);
        glBindBuffer(GL_TEXTURE_BUFFER, 0);
        glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, lineWidthRange);
    }

    /** @param mesh the body, or null for none */
    void setBody(TriMesh mesh) {
        hasBody = mesh != null;
        if (mesh == null) return;
        body.setTriangles(mesh.tri);
        body.setVertices(mesh.pos, mesh.vertexNormals(new float[mesh.pos.length]));
    }

    /** @param capsules #B*7 (ax, ay, az, bx, by, bz, radius), or null for none */
    void setBones(float[] capsules) {
        hasBones = capsules != null && capsules.length >= 7;
        if (!hasBones) return;
        CapsuleMesh m = new CapsuleMesh(capsules);
        bones.setTriangles(m.tri);
        bones.setVertices(m.pos, m.normal);
    }

    /** @param tri #F*3 cloth triangles, counter-clockwise from the front side, or null for no cloth */
    void setClothTriangles(int[] tri) {
        clothTri = tri;
        if (tri != null) cloth.setTriangles(tri);
    }

    /** @param pos #V*3 cloth positions for the current triangles */
    void setClothPositions(float[] pos) {
        if (clothNormals.length != pos.length) clothNormals = new float[pos.length];
        TriMesh.vertexNormals(pos, clothTri, clothNormals);
        cloth.setVertices(pos, clothNormals);
    }

    /** @param rgb #F colours {@code 0xRRGGBB}, or null for the front/back colours */
    void setTriangleColors(int[] rgb) {
        triangleColors = rgb != null;
        if (rgb == null) return;
        int[] texels = new int[rgb.length];
        for (int i = 0; i < rgb.length; i++) {
            int c = rgb[i];
            // RGBA8 texels as little-endian ints: red in the lowest byte
            texels[i] = 0xFF000000 | ((c & 0xFF) << 16) | (c & 0xFF00) | ((c >> 16) & 0xFF);
        }
        glBindBuffer(GL_TEXTURE_BUFFER, triangleColorBuffer);
        glBufferData(GL_TEXTURE_BUFFER, texels, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_TEXTURE_BUFFER, 0);
    }

    void setWireframe(boolean on) {
        wireframe = on;
    }

    void setOverlay(Overlay o) {
        overlay = o;
        glBindBuffer(GL_ARRAY_BUFFER, overlayPositions);
        glBufferData(GL_ARRAY_BUFFER, o.xyz, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, overlayColors);
        glBufferData(GL_ARRAY_BUFFER, o.rgba, GL_DYNAMIC_DRAW);
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }

    /**
     * Draws a frame and reads it back into an image.
     *
     * @param camera the camera, {@link Camera#update updated} to the size of dest
     * @param dest   the image to fill
     * @return dest
     */
    BufferedImage draw(Camera camera, BufferedImage dest) {
        draw(camera, dest.getWidth(), dest.getHeight());
        return target.readInto(dest);
    }

    /**
     * Draws a frame and reads it back as packed ARGB.
     *
     * @param camera the camera, updated to the size given
     * @param width  pixels
     * @param height pixels
     * @param argb   at least width*height ints
     * @return argb
     */
    int[] draw(Camera camera, int width, int height, int[] argb) {
        draw(camera, width, height);
        return target.readInto(argb);
    }

    private void draw(Camera camera, int width, int height) {
        target.bind(width, height);
        glClearColor(((Palette.BACKGROUND_3D >> 16) & 0xFF) / 255f, ((Palette.BACKGROUND_3D >> 8) & 0xFF) / 255f,
                (Palette.BACKGROUND_3D & 0xFF) / 255f, 1f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glEnable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);

        // shaded surfaces: body, then cloth (pushed back a little when a wireframe goes over it)
        glUseProgram(shaded.id);
        ShaderProgram.set(shadedView, camera.view());
        ShaderProgram.set(shadedProjection, camera.projection());
        glUniform1i(shadedTriangleColor, 0);
        glUniform1f(shadedAlpha, 1f);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_BUFFER, triangleColorTexture);
        if (wireframe) {
            glEnable(GL_POLYGON_OFFSET_FILL);
            glPolygonOffset(1f, 1f);
        }
        if (hasBody) {
            ShaderProgram.setColor(shadedFront, Palette.BODY);
            ShaderProgram.setColor(shadedBack, Palette.BODY);
            glUniform1i(shadedTriangleColors, 0);
            body.draw();
        }
        if (clothTri != null) {
            ShaderProgram.setColor(shadedFront, Palette.CLOTH_FRONT);
            ShaderProgram.setColor(shadedBack, Palette.CLOTH_BACK);
            glUniform1i(shadedTriangleColors, triangleColors ? 1 : 0);
            cloth.draw();
        }
        glDisable(GL_POLYGON_OFFSET_FILL);
        if (hasBones) {
            // bones lie inside the body: drawn over it, translucent, hiding only each other
            glClear(GL_DEPTH_BUFFER_BIT);
            glEnable(GL_BLEND);
            glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
            ShaderProgram.setColor(shadedFront, Palette.BONE);
            ShaderProgram.setColor(shadedBack, Palette.BONE);
            glUniform1i(shadedTriangleColors, 0);
            glUniform1f(shadedAlpha, 0.8f);
            bones.draw();
            glDisable(GL_BLEND);
        }
        glBindTexture(GL_TEXTURE_BUFFER, 0);

        // flat marks: wireframe, then overlay lines and points, blended over the surfaces
        glUseProgram(flat.id);
        ShaderProgram.set(flatView, camera.view());
        ShaderProgram.set(flatProjection, camera.projection());
        glEnable(GL_BLEND);
        glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
        if (wireframe) {
            glUniform1i(flatVertexColors, 0);
            glUniform1f(flatDepthBias, 0f);
            glUniform1i(flatRoundPoints, 0);
            glLineWidth(1f);
            glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
            float r = ((Palette.WIREFRAME >> 16) & 0xFF) / 255f, g = ((Palette.WIREFRAME >> 8) & 0xFF) / 255f, b = (Palette.WIREFRAME & 0xFF) / 255f;
            glUniform4f(flatColor, r, g, b, 0.3f);
            if (hasBody) body.draw();
            glUniform4f(flatColor, r, g, b, 0.55f);
            if (clothTri != null) cloth.draw();
            glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
        }
        drawOverlay();
        glDisable(GL_BLEND);
        glUseProgram(0);
    }

    private void drawOverlay() {
        if (overlay.partCount() == 0) return;
        glUniform1i(flatVertexColors, 1);
        glUniform1f(flatDepthBias, OVERLAY_DEPTH_BIAS);
        glEnable(GL_PROGRAM_POINT_SIZE);
        glBindVertexArray(overlayVao);
        for (int i = 0; i < overlay.partCount(); i++) {
            float size = overlay.size[i];
            if (overlay.kind[i] == Overlay.POINTS) {
                glUniform1i(flatRoundPoints, 1);
                glUniform1f(flatPointSize, size);
                glDrawArrays(GL_POINTS, overlay.first[i], overlay.count[i]);
            } else {
                glUniform1i(flatRoundPoints, 0);
                glLineWidth(Math.max(lineWidthRange[0], Math.min(lineWidthRange[1], size)));
                glDrawArrays(overlay.kind[i] == Overlay.LINE_LOOP ? GL_LINE_LOOP : GL_LINE_STRIP, overlay.first[i], overlay.count[i]);
            }
        }
        glBindVertexArray(0);
        glDisable(GL_PROGRAM_POINT_SIZE);
        glLineWidth(1f);
    }

    @Override
    public void close() {
        target.close();
        body.close();
        bones.close();
        cloth.close();
        glDeleteBuffers(new int[] {triangleColorBuffer, overlayPositions, overlayColors});
        glDeleteTextures(triangleColorTexture);
        glDeleteVertexArrays(overlayVao);
        shaded.close();
        flat.close();
    }
}
