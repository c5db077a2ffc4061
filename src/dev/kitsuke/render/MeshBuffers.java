package dev.kitsuke.render;

import static org.lwjgl.opengl.GL33C.*;

/**
 * A triangle mesh on the GPU: a vertex array with a position buffer (attribute 0), a normal buffer
 * (attribute 1) and an index buffer. Positions and normals can be replaced each frame without
 * touching the indices. GL thread only.
 */
final class MeshBuffers implements AutoCloseable {
    private final int vao = glGenVertexArrays();
    private final int positions = glGenBuffers();
    private final int normals = glGenBuffers();
    private final int indices = glGenBuffers();
    private final int usage;
    private int indexCount;
    private int vertexCount;

    /**
     * @param dynamic whether positions will change often (cloth) or stay (body)
     */
    MeshBuffers(boolean dynamic) {
        usage = dynamic ? GL_DYNAMIC_DRAW : GL_STATIC_DRAW;
        glBindVertexArray(vao);
        glBindBuffer(GL_ARRAY_BUFFER, positions);
        glVertexAttribPointer(0, 3, GL_FLOAT, false, 0, 0L);
        glEnableVertexAttribArray(0);
        glBindBuffer(GL_ARRAY_BUFFER, normals);
        glVertexAttribPointer(1, 3, GL_FLOAT, false, 0, 0L);
        glEnableVertexAttribArray(1);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices);
        glBindVertexArray(0);
    }

    /**
     * Replaces the triangles.
     *
     * @param tri #F*3 vertex indices
     */
    void setTriangles(int[] tri) {
        glBindVertexArray(vao);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, tri, GL_STATIC_DRAW);
        glBindVertexArray(0);
        indexCount = tri.length;
    }

    /**
     * Replaces positions and normals.
     *
     * @param pos    #V*3 packed xyz
     * @param normal #V*3 unit normals
     */
    void setVertices(float[] pos, float[] normal) {
        int n = pos.length / 3;
        glBindBuffer(GL_ARRAY_BUFFER, positions);
        if (n != vertexCount) {
            // reallocate only when the size changes; otherwise overwrite in place
            glBufferData(GL_ARRAY_BUFFER, pos, usage);
            glBindBuffer(GL_ARRAY_BUFFER, normals);
            glBufferData(GL_ARRAY_BUFFER, normal, usage);
            vertexCount = n;
        } else {
            glBufferSubData(GL_ARRAY_BUFFER, 0, pos);
            glBindBuffer(GL_ARRAY_BUFFER, normals);
            glBufferSubData(GL_ARRAY_BUFFER, 0, normal);
        }
        glBindBuffer(GL_ARRAY_BUFFER, 0);
    }

    /** Draws the triangles with the program in use. */
    void draw() {
        if (indexCount == 0) return;
        glBindVertexArray(vao);
        glDrawElements(GL_TRIANGLES, indexCount, GL_UNSIGNED_INT, 0L);
        glBindVertexArray(0);
    }

    @Override
    public void close() {
        glDeleteVertexArrays(vao);
        glDeleteBuffers(new int[] {positions, normals, indices});
    }
}
