package org.facefit.mapping;

import static org.junit.jupiter.api.Assertions.assertTrue;

import org.facefit.data.EmbeddedData;
import org.facefit.mesh.Subdivision;
import org.facefit.project.Project;
import org.junit.jupiter.api.Test;

/**
 * A windowed template drag computes its rows of M with the polygon split into a moving part (exact)
 * and a fixed part (interpolated from a grid, param.DragRows); against the same drag with every row
 * over the whole polygon (exact kernel) the UVs agree to a hundredth of a texture pixel.
 */
class DragRowsSessionTest {
    /** Texture size of the session (pixels per UV unit). */
    static final int TEXTURE = 512;
    /**
     * Split rows against exact kernel rows along the same drag, texture pixels at 512²: far below the
     * drag preview's own error against the exact map (0.30 px at 3k for a 5 % widening, MappingSessionTest).
     */
    static final double TOL_SPLIT_PX = 0.01;
    /**
     * A drag worth testing moves some UV by more than this against the start, pixels (the mouth's
     * texture contour is fixed, so a template drag moves the face UVs by a fraction of a pixel to a pixel).
     */
    static final double MIN_DRAG_PX = 0.2;

    private static MappingSession fitted(int levels, boolean split) {
        MappingSession s = new MappingSession(Project.defaultProject(), Subdivision.loop(EmbeddedData.genericHead(), levels), TEXTURE, TEXTURE)
                .untangle(false).splitDragRows(split);
        s.solve();
        s.fitTemplates();
        return s;
    }

    private static double maxPx(double[] a, double[] b) {
        double m = 0;
        for (int i = 0; i < a.length; i += 2) m = Math.max(m, Math.hypot(a[i] - b[i], a[i + 1] - b[i + 1]) * TEXTURE);
        return m;
    }

    /** A cumulative mouth drag of {@code steps} steps (wider by 3 % and the curves by 0.006 dm per step), then back. */
    private static void dragBothWays(int levels, int steps) {
        MappingSession fast = fitted(levels, true), exact = fitted(levels, false);
        double[] start = fast.uvs().clone();
        double[] q = fast.templateParameters(MappingSession.MOUTH);
        double worst = 0, moved = 0;
        for (int k = 0; k < 2 * steps; k++) {
            int dir = k < steps ? 1 : -1;
            q[0] *= dir > 0 ? 1.03 : 1 / 1.03;
            for (int i = 1; i < q.length; i++) q[i] += dir * 0.006;
            fast.setTemplateParameters(MappingSession.MOUTH, q);
            exact.setTemplateParameters(MappingSession.MOUTH, q);
            double[] a = fast.uvs(), b = exact.uvs();
            worst = Math.max(worst, maxPx(a, b));
            moved = Math.max(moved, maxPx(a, start));
        }
        assertTrue(fast.lastDragWindowUnknowns() > 0, "the drag took the windowed path");
        assertTrue(moved > MIN_DRAG_PX, "the drag moved the map by " + moved + " px");
        assertTrue(worst <= TOL_SPLIT_PX, "split rows differ from exact rows by " + worst + " px (levels " + levels + ")");
        System.out.printf("DragRowsSessionTest levels %d: split vs exact rows max %.5f px over %d steps (map moved %.1f px)%n", levels, worst, 2 * steps, moved);
    }

    @Test
    void splitRowsEqualExactRowsAlongAMouthDragAt3k() {
        dragBothWays(0, 5);
    }

    @Test
    void splitRowsEqualExactRowsAlongAMouthDragAt13k() {
        dragBothWays(1, 2);
    }
}
