package org.facefit.mesh.io;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class TriangulatorTest {
    /** Sum of triangle areas vs. shoelace area of the polygon. */
    static final double TOL_AREA = 1e-9;

    private static double area2(double[] p, int a, int b, int c) {
        return (p[3 * b] - p[3 * a]) * (p[3 * c + 1] - p[3 * a + 1]) - (p[3 * b + 1] - p[3 * a + 1]) * (p[3 * c] - p[3 * a]);
    }

    @Test
    void randomStarShapedPolygonsAreTiledWithPositiveTriangles() {
        Random r = new Random(5);
        Triangulator tr = new Triangulator();
        for (int trial = 0; trial < 200; trial++) {
            int n = 4 + r.nextInt(30);
            double[] p = new double[3 * n];
            int[] poly = new int[n];
            double shoelace = 0;
            for (int i = 0; i < n; i++) {
                double a = 2 * Math.PI * (i + 0.3 * r.nextDouble()) / n, rad = 0.2 + r.nextDouble();
                p[3 * i] = rad * Math.cos(a);
                p[3 * i + 1] = rad * Math.sin(a);
                poly[i] = i;
            }
            for (int i = 0; i < n; i++) {
                int j = (i + 1) % n;
                shoelace += p[3 * i] * p[3 * j + 1] - p[3 * j] * p[3 * i + 1];
            }
            int[] out = new int[3 * (n - 2)];
            assertEquals(n - 2, tr.triangulate(p, poly, n, out));
            double sum = 0;
            for (int t = 0; t < n - 2; t++) {
                double a2 = area2(p, out[3 * t], out[3 * t + 1], out[3 * t + 2]);
                assertTrue(a2 > 0, "trial " + trial + " triangle " + t + " is counter-clockwise");
                sum += a2;
            }
            assertEquals(shoelace, sum, TOL_AREA, "trial " + trial);
        }
    }

    @Test
    void degenerateAndSelfIntersectingPolygonsStillGiveNMinus2Triangles() {
        Triangulator tr = new Triangulator();
        double[] collinear = {0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0, 4, 0, 0};
        int[] out = new int[9];
        assertEquals(3, tr.triangulate(collinear, new int[] {0, 1, 2, 3, 4}, 5, out));
        double[] bowtie = {0, 0, 0, 1, 1, 0, 1, 0, 0, 0, 1, 0};
        int[] o2 = new int[6];
        assertEquals(2, tr.triangulate(bowtie, new int[] {0, 1, 2, 3}, 4, o2));
        for (int c : o2) assertTrue(c >= 0 && c < 4);
    }
}
