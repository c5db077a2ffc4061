package dev.kitsuke.render;

import static org.lwjgl.opengl.GL33C.*;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import org.joml.Matrix4fc;
import org.lwjgl.system.MemoryStack;

/**
 * A linked GLSL program made from a vertex and a fragment shader stored as resources beside this
 * class ({@code name.vert}, {@code name.frag}). GL thread only.
 */
final class ShaderProgram implements AutoCloseable {
    final int id;

    /**
     * @param name the resource base name, e.g. {@code "mesh"}
     * @throws IllegalStateException when a shader does not compile or the program does not link
     */
    ShaderProgram(String name) {
        int vs = compile(GL_VERTEX_SHADER, name + ".vert");
        int fs = compile(GL_FRAGMENT_SHADER, name + ".frag");
        id = glCreateProgram();
        glAttachShader(id, vs);
        glAttachShader(id, fs);
        glLinkProgram(id);
        glDeleteShader(vs);
        glDeleteShader(fs);
        if (glGetProgrami(id, GL_LINK_STATUS) != GL_TRUE) {
            String log = glGetProgramInfoLog(id);
            glDeleteProgram(id);
            throw new IllegalStateException("shader program " + name + " does not link: " + log.strip());
        }
    }

    private static int compile(int type, String resource) {
        String source;
        try (InputStream in = ShaderProgram.class.getResourceAsStream(resource)) {
            if (in == null) throw new IllegalStateException("missing shader resource " + resource);
            source = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
        int shader = glCreateShader(type);
        glShaderSource(shader, source);
        glCompileShader(shader);
        if (glGetShaderi(shader, GL_COMPILE_STATUS) != GL_TRUE) {
            String log = glGetShaderInfoLog(shader);
            glDeleteShader(shader);
            throw new IllegalStateException("shader " + resource + " does not compile: " + log.strip());
        }
        return shader;
    }

    /** @return the location of a uniform ({@code -1} when the compiler dropped it) */
    int uniform(String name) {
        return glGetUniformLocation(id, name);
    }

    /** Sets a mat4 uniform of the program in use. */
    static void set(int location, Matrix4fc m) {
        try (MemoryStack stack = MemoryStack.stackPush()) {
            glUniformMatrix4fv(location, false, m.get(stack.mallocFloat(16)));
        }
    }

    /** Sets a vec3 uniform of the program in use from a {@code 0xRRGGBB} colour. */
    static void setColor(int location, int rgb) {
        glUniform3f(location, ((rgb >> 16) & 0xFF) / 255f, ((rgb >> 8) & 0xFF) / 255f, (rgb & 0xFF) / 255f);
    }

    @Override
    public void close() {
        glDeleteProgram(id);
    }
}
