package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.HashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;

class HoleTriangulationTest {
    static final double TOL_AREA = 1e-12;

    /** A thin, non-convex slit (a "mouth" with a bent upper lip) tilted out of the xy plane. */
    static double[] slit(int n) {
        double[] p = new double[3 * 2 * n];
        for (int k = 0; k < n; k++) { // upper chain left→right, then lower chain right→left
            double x = -0.95 + 1.9 * k / (n - 1);
            double up = 0.1 * (1 - x * x) - 0.05 * Math.exp(-20 * x * x); // dent in the middle: non-convex
            double lo = -0.1 * (1 - x * x);
            set(p, k, x, up);
            set(p, 2 * n - 1 - k, x, lo);
        }
        return p;
    }

    static void set(double[] p, int i, double x, double y) {
        // tilted by 30° about the x axis
        p[3 * i] = x; p[3 * i + 1] = y * Math.cos(0.5); p[3 * i + 2] = y * Math.sin(0.5);
    }

    @Test
    void fillsASimpleLoopWithNMinus2TrianglesCoveringItsArea() {
        int n = 12;
        double[] p = slit(n);
        int[] loop = new int[2 * n];
        for (int k = 0; k < loop.length; k++) loop[k] = loop.length - 1 - k; // counter-clockwise in the xy view
        int[] t = HoleTriangulation.fill(p, loop);
        assertEquals(3 * (loop.length - 2), t.length);
        // every loop edge once, reversed; the polygon's (planar, untilted) area equals the triangles' total
        Map<Long, Integer> edges = new HashMap<>();
        double area = 0;
        for (int i = 0; i < t.length; i += 3) {
            double a = signedXyArea(p, t[i], t[i + 1], t[i + 2]);
            assertTrue(a < 0, "triangle " + i / 3 + " must run against the (counter-clockwise) loop");
            area += a;
            for (int j = 0; j < 3; j++) edges.merge(((long) t[i + j] << 32) | t[i + (j + 1) % 3], 1, Integer::sum);
        }
        double poly = 0;
        for (int k = 0; k < loop.length; k++) {
            int a = loop[k], b = loop[(k + 1) % loop.length];
            poly += (p[3 * a] * p[3 * b + 1] - p[3 * b] * p[3 * a + 1]) / 2;
            assertEquals(1, edges.getOrDefault(((long) b << 32) | a, 0), "loop edge " + a + "→" + b + " reversed once");
        }
        assertEquals(-poly, area, TOL_AREA);
    }

    static double signedXyArea(double[] p, int a, int b, int c) {
        return ((p[3 * b] - p[3 * a]) * (p[3 * c + 1] - p[3 * a + 1]) - (p[3 * b + 1] - p[3 * a + 1]) * (p[3 * c] - p[3 * a])) / 2;
    }
}
