package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import java.nio.FloatBuffer;
import java.util.HashMap;
import java.util.Map;
import org.joml.Matrix4fc;
import org.lwjgl.system.MemoryStack;

/** A linked GLSL 330 program with cached uniform locations. Needs a current context. */
final class ShaderProgram {
    private final String name;
    private final int id;
    private final Map<String, Integer> locations = new HashMap<>();

    ShaderProgram(String name, String vertex, String geometry, String fragment) {
        this.name = name;
        int vs = compile(GL_VERTEX_SHADER, vertex);
        int gs = geometry == null ? 0 : compile(GL_GEOMETRY_SHADER, geometry);
        int fs = compile(GL_FRAGMENT_SHADER, fragment);
        id = glCreateProgram();
        glAttachShader(id, vs);
        if (gs != 0) glAttachShader(id, gs);
        glAttachShader(id, fs);
        glLinkProgram(id);
        glDeleteShader(vs);
        if (gs != 0) glDeleteShader(gs);
        glDeleteShader(fs);
        if (glGetProgrami(id, GL_LINK_STATUS) != GL_TRUE) {
            String log = glGetProgramInfoLog(id).trim();
            glDeleteProgram(id);
            throw new IllegalStateException("shader program " + name + " does not link: " + log.replace('\n', ' '));
        }
    }

    private int compile(int type, String source) {
        int s = glCreateShader(type);
        glShaderSource(s, source);
        glCompileShader(s);
        if (glGetShaderi(s, GL_COMPILE_STATUS) != GL_TRUE) {
            String log = glGetShaderInfoLog(s).trim();
            glDeleteShader(s);
            throw new IllegalStateException("shader " + name + " does not compile: " + log.replace('\n', ' '));
        }
        return s;
    }

    void use() {
        glUseProgram(id);
    }

    private int loc(String uniform) {
        return locations.computeIfAbsent(uniform, u -> glGetUniformLocation(id, u));
    }

    void set(String u, Matrix4fc m) {
        try (MemoryStack stack = MemoryStack.stackPush()) {
            FloatBuffer fb = stack.mallocFloat(16);
            m.get(fb);
            glUniformMatrix4fv(loc(u), false, fb);
        }
    }

    void set(String u, float v) { glUniform1f(loc(u), v); }
    void set(String u, int v) { glUniform1i(loc(u), v); }
    void set(String u, boolean v) { glUniform1i(loc(u), v ? 1 : 0); }
    void set(String u, float x, float y) { glUniform2f(loc(u), x, y); }
    void set(String u, float x, float y, float z) { glUniform3f(loc(u), x, y, z); }

    /** Sets a vec3 uniform from 0xRRGGBB. */
    void setRgb(String u, int rgb) {
        glUniform3f(loc(u), ((rgb >> 16) & 255) / 255f, ((rgb >> 8) & 255) / 255f, (rgb & 255) / 255f);
    }

    void delete() {
        glDeleteProgram(id);
    }
}
