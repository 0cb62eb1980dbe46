package org.facefit.ui;

import static org.lwjgl.opengl.GL33C.*;

import java.awt.image.BufferedImage;
import java.nio.ByteBuffer;
import java.nio.FloatBuffer;
import org.facefit.mesh.Mesh;
import org.joml.Matrix4f;
import org.joml.Vector3f;
import org.lwjgl.system.MemoryStack;
import org.lwjgl.system.MemoryUtil;

/**
 * A small OpenGL 3.3 core renderer for the main window, used until the shared
 * {@code org.facefit.render.SceneRenderer} is merged. Draws one mesh unindexed (three corners per
 * triangle, so UV seams and flat normals need no splitting), with a headlight, an optional texture and
 * edges from barycentric coordinates (one pass, no geometry shader). Call every method with the GL
 * context current.
 */
final class StopgapRenderer {
    private static final String VERTEX = """
            #version 330 core
            layout(location = 0) in vec3 aPos;
            layout(location = 1) in vec3 aNormal;
            layout(location = 2) in vec2 aUv;
            layout(location = 3) in vec3 aBary;
            uniform mat4 uView;
            uniform mat4 uProj;
            out vec3 vNormal;
            out vec2 vUv;
            out vec3 vBary;
            void main() {
                vNormal = mat3(uView) * aNormal;
                vUv = aUv;
                vBary = aBary;
                gl_Position = uProj * uView * vec4(aPos, 1.0);
            }
            """;
    private static final String FRAGMENT = """
            #version 330 core
            in vec3 vNormal;
            in vec2 vUv;
            in vec3 vBary;
            uniform int uMode;       // 0 shaded, 1 textured, 2 wireframe
            uniform bool uEdges;
            uniform bool uHasTexture;
            uniform sampler2D uTexture;
            uniform vec3 uEdgeColour;
            uniform vec3 uBackground;
            out vec4 fragColour;
            void main() {
                vec3 n = normalize(vNormal);
                float light = 0.25 + 0.75 * abs(n.z);
                vec3 base = vec3(0.78, 0.74, 0.70);
                if (uMode == 1 && uHasTexture) base = texture(uTexture, vUv).rgb;
                vec3 colour = uMode == 2 ? uBackground : base * light;
                if (uEdges || uMode == 2) {
                    vec3 d = fwidth(vBary);
                    vec3 a = smoothstep(vec3(0.0), d * 1.2, vBary);
                    float edge = 1.0 - min(min(a.x, a.y), a.z);
                    colour = mix(colour, uEdgeColour, edge);
                }
                fragColour = vec4(colour, 1.0);
            }
            """;

    private int program, vao, vbo, texture;
    private int vertexCount;
    private boolean hasTexture;
    private Mesh mesh;
    private long uploadedVersion = -1;
    private BufferedImage pendingTexture;
    private final float[] background = {0.93f, 0.94f, 0.95f};
    private final Matrix4f view = new Matrix4f(), proj = new Matrix4f();

    void init() {
        program = link(compile(GL_VERTEX_SHADER, VERTEX), compile(GL_FRAGMENT_SHADER, FRAGMENT));
        vao = glGenVertexArrays();
        vbo = glGenBuffers();
        texture = glGenTextures();
        glEnable(GL_DEPTH_TEST);
    }

    void setMesh(Mesh m) {
        mesh = m;
        uploadedVersion = -1;
    }

    void setTexture(BufferedImage image) {
        pendingTexture = image;
        if (image == null) hasTexture = false;
    }

    void setBackground(float r, float g, float b) {
        background[0] = r;
        background[1] = g;
        background[2] = b;
    }

    void render(OrbitCamera camera, ViewMode mode, boolean edges, int width, int height) {
        glViewport(0, 0, width, height);
        glClearColor(background[0], background[1], background[2], 1f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (pendingTexture != null) uploadTexture();
        if (mesh == null) return;
        if (uploadedVersion != mesh.positionsVersion() + 31 * mesh.texCoordsVersion()) upload();
        glUseProgram(program);
        try (MemoryStack s = MemoryStack.stackPush()) {
            FloatBuffer fb = s.mallocFloat(16);
            glUniformMatrix4fv(glGetUniformLocation(program, "uView"), false, camera.view(view).get(fb));
            glUniformMatrix4fv(glGetUniformLocation(program, "uProj"), false, camera.projection(width, height, proj).get(fb));
        }
        glUniform1i(glGetUniformLocation(program, "uMode"), mode.ordinal());
        glUniform1i(glGetUniformLocation(program, "uEdges"), edges ? 1 : 0);
        glUniform1i(glGetUniformLocation(program, "uHasTexture"), hasTexture && mesh.hasTexCoords() ? 1 : 0);
        glUniform1i(glGetUniformLocation(program, "uTexture"), 0);
        boolean dark = background[0] < 0.5f;
        glUniform3f(glGetUniformLocation(program, "uEdgeColour"), dark ? 0.85f : 0.15f, dark ? 0.85f : 0.2f, dark ? 0.9f : 0.3f);
        glUniform3f(glGetUniformLocation(program, "uBackground"), background[0], background[1], background[2]);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture);
        glBindVertexArray(vao);
        glDrawArrays(GL_TRIANGLES, 0, vertexCount);
        glBindVertexArray(0);
    }

    /** Interleaves position, smooth normal, uv and barycentric per corner: 11 floats. */
    private void upload() {
        double[] p = mesh.positions();
        int[] t = mesh.triangles();
        double[] n = vertexNormals(mesh);
        double[] uv = mesh.texCoords();
        int[] tuv = mesh.triangleTexCoords();
        vertexCount = t.length;
        FloatBuffer buf = MemoryUtil.memAllocFloat(vertexCount * 11);
        try {
            for (int c = 0; c < t.length; c++) {
                int v = t[c];
                buf.put((float) p[3 * v]).put((float) p[3 * v + 1]).put((float) p[3 * v + 2]);
                buf.put((float) n[3 * v]).put((float) n[3 * v + 1]).put((float) n[3 * v + 2]);
                if (uv != null) buf.put((float) uv[2 * tuv[c]]).put((float) uv[2 * tuv[c] + 1]);
                else buf.put(0f).put(0f);
                int k = c % 3;
                buf.put(k == 0 ? 1f : 0f).put(k == 1 ? 1f : 0f).put(k == 2 ? 1f : 0f);
            }
            buf.flip();
            glBindVertexArray(vao);
            glBindBuffer(GL_ARRAY_BUFFER, vbo);
            glBufferData(GL_ARRAY_BUFFER, buf, GL_STATIC_DRAW);
            int stride = 11 * Float.BYTES;
            glVertexAttribPointer(0, 3, GL_FLOAT, false, stride, 0);
            glVertexAttribPointer(1, 3, GL_FLOAT, false, stride, 3L * Float.BYTES);
            glVertexAttribPointer(2, 2, GL_FLOAT, false, stride, 6L * Float.BYTES);
            glVertexAttribPointer(3, 3, GL_FLOAT, false, stride, 8L * Float.BYTES);
            for (int i = 0; i < 4; i++) glEnableVertexAttribArray(i);
            glBindVertexArray(0);
        } finally {
            MemoryUtil.memFree(buf);
        }
        uploadedVersion = mesh.positionsVersion() + 31 * mesh.texCoordsVersion();
    }

    /** Area-weighted vertex normals (sum of unnormalised face normals). */
    static double[] vertexNormals(Mesh m) {
        double[] p = m.positions();
        int[] t = m.triangles();
        double[] n = new double[p.length];
        Vector3f a = new Vector3f(), b = new Vector3f(), c = new Vector3f();
        for (int f = 0; f < t.length; f += 3) {
            a.set(p[3 * t[f]], p[3 * t[f] + 1], p[3 * t[f] + 2]);
            b.set(p[3 * t[f + 1]], p[3 * t[f + 1] + 1], p[3 * t[f + 1] + 2]).sub(a);
            c.set(p[3 * t[f + 2]], p[3 * t[f + 2] + 1], p[3 * t[f + 2] + 2]).sub(a);
            b.cross(c);
            for (int k = 0; k < 3; k++) {
                n[3 * t[f + k]] += b.x;
                n[3 * t[f + k] + 1] += b.y;
                n[3 * t[f + k] + 2] += b.z;
            }
        }
        for (int v = 0; v < n.length; v += 3) {
            double len = Math.sqrt(n[v] * n[v] + n[v + 1] * n[v + 1] + n[v + 2] * n[v + 2]);
            if (len > 0) {
                n[v] /= len;
                n[v + 1] /= len;
                n[v + 2] /= len;
            }
        }
        return n;
    }

    private void uploadTexture() {
        BufferedImage img = pendingTexture;
        pendingTexture = null;
        int w = img.getWidth(), h = img.getHeight();
        ByteBuffer px = MemoryUtil.memAlloc(w * h * 4);
        try {
            // OBJ's v runs up, images run down: upload bottom row first.
            for (int y = h - 1; y >= 0; y--) {
                for (int x = 0; x < w; x++) {
                    int argb = img.getRGB(x, y);
                    px.put((byte) (argb >> 16)).put((byte) (argb >> 8)).put((byte) argb).put((byte) (argb >>> 24));
                }
            }
            px.flip();
            glBindTexture(GL_TEXTURE_2D, texture);
            glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
            glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, px);
            glGenerateMipmap(GL_TEXTURE_2D);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
            glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
            hasTexture = true;
        } finally {
            MemoryUtil.memFree(px);
        }
    }

    void dispose() {
        glDeleteProgram(program);
        glDeleteBuffers(vbo);
        glDeleteVertexArrays(vao);
        glDeleteTextures(texture);
    }

    private static int compile(int type, String src) {
        int s = glCreateShader(type);
        glShaderSource(s, src);
        glCompileShader(s);
        if (glGetShaderi(s, GL_COMPILE_STATUS) == GL_FALSE) throw new IllegalStateException("shader: " + glGetShaderInfoLog(s));
        return s;
    }

    private static int link(int vs, int fs) {
        int p = glCreateProgram();
        glAttachShader(p, vs);
        glAttachShader(p, fs);
        glLinkProgram(p);
        if (glGetProgrami(p, GL_LINK_STATUS) == GL_FALSE) throw new IllegalStateException("program: " + glGetProgramInfoLog(p));
        glDeleteShader(vs);
        glDeleteShader(fs);
        return p;
    }
}
