package org.facefit.render;

import static org.lwjgl.opengl.GL33C.*;

import java.util.ArrayList;
import java.util.List;

/**
 * The overlay pass of {@link SceneRenderer}: marker discs ({@link OverlayPoint}) and polylines (the
 * template curves, as screen-space quads from {@link Shaders#LINE_GS}), each either on top of everything
 * or depth-tested with a small offset towards the eye. Their vertices go up on the first frame after a
 * change. One drawing thread.
 */
final class OverlayPass {
    /** Depth offset (NDC units) of depth-tested overlays towards the eye. */
    static final float DEPTH_BIAS = 4e-4f;

    private final List<int[]> lineRanges = new ArrayList<>();
    private List<OverlayPoint> points = List.of();
    private float pointDiameter = 9f;
    private boolean pointsOnTop = true;
    private boolean pointsChanged = true;
    private List<Polyline> polylines = List.of();
    private boolean polylinesChanged = true;
    private ShaderProgram pointProgram;
    private ShaderProgram lineProgram;
    private int pointVao;
    private int pointVbo;
    private int lineVao;
    private int lineVbo;
    private int pointCount;

    void init() {
        pointProgram = new ShaderProgram("points", Shaders.OVERLAY_VS, null, Shaders.POINT_FS);
        lineProgram = new ShaderProgram("lines", Shaders.OVERLAY_VS, Shaders.LINE_GS, Shaders.LINE_FS);
        pointVao = glGenVertexArrays();
        glBindVertexArray(pointVao);
        pointVbo = GlUploads.interleavedPositionColor();
        lineVao = glGenVertexArrays();
        glBindVertexArray(lineVao);
        lineVbo = GlUploads.interleavedPositionColor();
        glBindVertexArray(0);
        pointsChanged = true;
        polylinesChanged = true;
    }

    void setPoints(List<OverlayPoint> pts, float diameterPixels, boolean onTop) {
        points = pts == null ? List.of() : List.copyOf(pts);
        pointDiameter = Math.max(1f, diameterPixels);
        pointsOnTop = onTop;
        pointsChanged = true;
    }

    List<OverlayPoint> points() { return points; }

    float pointDiameter() { return pointDiameter; }

    boolean pointsOnTop() { return pointsOnTop; }

    void setPolylines(List<Polyline> lines) {
        polylines = lines == null ? List.of() : List.copyOf(lines);
        polylinesChanged = true;
    }

    List<Polyline> polylines() { return polylines; }

    /** Uploads the points if they changed; returns whether they did (the labels follow them). */
    boolean syncPoints() {
        if (!pointsChanged) return false;
        float[] data = new float[points.size() * 6];
        int i = 0;
        for (OverlayPoint pt : points) {
            i = putVertex(data, i, pt.x(), pt.y(), pt.z(), pt.rgb());
        }
        GlUploads.replace(pointVbo, data);
        pointCount = points.size();
        pointsChanged = false;
        return true;
    }

    void syncPolylines() {
        if (!polylinesChanged) return;
        lineRanges.clear();
        int total = 0;
        for (Polyline pl : polylines) total += segments(pl);
        float[] data = new float[total * 2 * 6];
        int i = 0;
        int first = 0;
        for (Polyline pl : polylines) {
            int n = pl.pointCount();
            int segs = segments(pl);
            double[] p = pl.xyz();
            for (int s = 0; s < segs; s++) {
                int a = s, b = (s + 1) % n;
                i = putVertex(data, i, p[3 * a], p[3 * a + 1], p[3 * a + 2], pl.rgb());
                i = putVertex(data, i, p[3 * b], p[3 * b + 1], p[3 * b + 2], pl.rgb());
            }
            lineRanges.add(new int[] {first, 2 * segs});
            first += 2 * segs;
        }
        GlUploads.replace(lineVbo, data);
        polylinesChanged = false;
    }

    private static int segments(Polyline pl) {
        int n = pl.pointCount();
        if (n < 2) return 0;
        return pl.closed() && n > 2 ? n : n - 1;
    }

    private static int putVertex(float[] d, int i, double x, double y, double z, int rgb) {
        d[i++] = (float) x;
        d[i++] = (float) y;
        d[i++] = (float) z;
        d[i++] = ((rgb >> 16) & 255) / 255f;
        d[i++] = ((rgb >> 8) & 255) / 255f;
        d[i++] = (rgb & 255) / 255f;
        return i;
    }

    boolean hasLines() { return !lineRanges.isEmpty(); }

    boolean hasPoints() { return pointCount > 0; }

    void drawLines(ViewMatrices m) {
        ShaderProgram p = lineProgram;
        p.use();
        p.set("uViewProj", m.viewProj);
        p.set("uPointSize", 1f);
        p.set("uViewport", m.width, m.height);
        glBindVertexArray(lineVao);
        for (int i = 0; i < lineRanges.size(); i++) {
            Polyline pl = polylines.get(i);
            int[] r = lineRanges.get(i);
            if (r[1] == 0) continue;
            depth(pl.onTop(), p);
            p.set("uWidth", pl.widthPixels());
            glDrawArrays(GL_LINES, r[0], r[1]);
        }
        glEnable(GL_DEPTH_TEST);
    }

    void drawPoints(ViewMatrices m) {
        ShaderProgram p = pointProgram;
        p.use();
        p.set("uViewProj", m.viewProj);
        p.set("uPointSize", pointDiameter);
        depth(pointsOnTop, p);
        glEnable(GL_PROGRAM_POINT_SIZE);
        glBindVertexArray(pointVao);
        glDrawArrays(GL_POINTS, 0, pointCount);
        glDisable(GL_PROGRAM_POINT_SIZE);
        glEnable(GL_DEPTH_TEST);
    }

    /** On top: no depth test; else depth-tested, {@link #DEPTH_BIAS} towards the eye. */
    static void depth(boolean onTop, ShaderProgram p) {
        if (onTop) {
            glDisable(GL_DEPTH_TEST);
            p.set("uDepthBias", 0f);
        } else {
            glEnable(GL_DEPTH_TEST);
            glDepthFunc(GL_LEQUAL);
            p.set("uDepthBias", DEPTH_BIAS);
        }
    }

    void delete() {
        pointProgram.delete();
        lineProgram.delete();
        glDeleteBuffers(new int[] {pointVbo, lineVbo});
        glDeleteVertexArrays(new int[] {pointVao, lineVao});
    }
}
