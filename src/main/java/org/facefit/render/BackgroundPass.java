package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

/**
 * The background pass of {@link SceneRenderer}: a vertical gradient from one full-screen triangle, drawn
 * first and without depth. (Drawing it after the surface at the far plane, so that only uncovered pixels
 * are shaded, measured no faster on llvmpipe: the full-screen triangle's cost is its rasterisation, not
 * its shading.)
 */
final class BackgroundPass {
    private int top = SceneRenderer.DEFAULT_BACKGROUND_TOP;
    private int bottom = SceneRenderer.DEFAULT_BACKGROUND_BOTTOM;
    private ShaderProgram program;
    private int emptyVao;

    void init() {
        program = new ShaderProgram("background", Shaders.BACKGROUND_VS, null, Shaders.BACKGROUND_FS);
        emptyVao = glGenVertexArrays();
    }

    /** Top and bottom colours, 0xRRGGBB. */
    void set(int topRgb, int bottomRgb) {
        top = topRgb;
        bottom = bottomRgb;
    }

    int top() { return top; }

    int bottom() { return bottom; }

    void draw() {
        glDisable(GL_DEPTH_TEST);
        glDepthMask(false);
        program.use();
        program.setRgb("uTop", top);
        program.setRgb("uBottom", bottom);
        glBindVertexArray(emptyVao);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        glDepthMask(true);
    }

    void delete() {
        program.delete();
        glDeleteVertexArrays(emptyVao);
    }
}
