package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import java.util.ArrayList;
import java.util.List;

/**
 * The label pass of {@link SceneRenderer}: the number of each labelled {@link OverlayPoint}, one point
 * sprite per digit ({@link LabelFont}) to the upper right of its disc, white on a dark box. Depth-tested
 * labels sit beside their point, over surface that may be nearer (a nose), so they take a larger offset
 * than the discs.
 */
final class LabelPass {
    /** Label digits are 3×5 font pixels of this many screen pixels each. */
    static final int SCALE = 2;
    /** Depth offset (NDC units) of depth-tested labels towards the eye. */
    static final float DEPTH_BIAS = 1e-2f;

    private ShaderProgram program;
    private int vao;
    private int vbo;
    private int glyphCount;

    void init() {
        program = new ShaderProgram("labels", Shaders.LABEL_VS, null, Shaders.LABEL_FS);
        vao = glGenVertexArrays();
        glBindVertexArray(vao);
        vbo = GlUploads.interleavedPositionColor();
        glBindVertexArray(0);
    }

    /** Uploads the digits of the labelled {@code points}, placed beside discs of {@code pointDiameter} pixels. */
    void sync(List<OverlayPoint> points, float pointDiameter) {
        // One sprite per digit, to the upper right of the disc (offsets in pixels, y up).
        List<float[]> glyphs = new ArrayList<>();
        float s = SCALE;
        for (OverlayPoint pt : points) {
            if (pt.label() < 0) continue;
            String digits = Integer.toString(pt.label());
            float x0 = pointDiameter / 2 + 1 + 3 * s;   // sprite centre = cell area left edge + 3 cells
            float y0 = pointDiameter / 2 + 1;
            for (int k = 0; k < digits.length(); k++) {
                glyphs.add(new float[] {(float) pt.x(), (float) pt.y(), (float) pt.z(), digits.charAt(k) - '0', x0 + 4 * s * k, y0});
            }
        }
        float[] ld = new float[glyphs.size() * 6];
        for (int g = 0; g < glyphs.size(); g++) System.arraycopy(glyphs.get(g), 0, ld, 6 * g, 6);
        GlUploads.replace(vbo, ld);
        glyphCount = glyphs.size();
    }

    boolean hasGlyphs() { return glyphCount > 0; }

    void draw(ViewMatrices m, boolean onTop) {
        ShaderProgram p = program;
        p.use();
        p.set("uViewProj", m.viewProj);
        p.set("uViewport", m.width, m.height);
        p.set("uSpriteSize", 6f * SCALE);
        for (int i = 0; i < LabelFont.GLYPHS.length; i++) p.set("uGlyphs[" + i + "]", LabelFont.GLYPHS[i]);
        p.setRgb("uTextColor", 0xFFFFFF);
        p.setRgb("uBoxColor", 0x202020);
        OverlayPass.depth(onTop, p);
        if (!onTop) p.set("uDepthBias", DEPTH_BIAS);
        glEnable(GL_PROGRAM_POINT_SIZE);
        glBindVertexArray(vao);
        glDrawArrays(GL_POINTS, 0, glyphCount);
        glDisable(GL_PROGRAM_POINT_SIZE);
        glEnable(GL_DEPTH_TEST);
    }

    void delete() {
        program.delete();
        glDeleteBuffers(vbo);
        glDeleteVertexArrays(vao);
    }
}
