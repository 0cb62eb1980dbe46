package org.facefit.image;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class TriangleRasterTest {
    /** Barycentric coordinates reproduce the grid point up to rounding. */
    static final double TOL_POSITION = 1e-12;
    /** The shared-edge slack the texture fill uses. */
    static final double EDGE_EPS = 1e-9;

    @Test
    void twoTrianglesOfASquareCoverEveryPixelCentreAndTheSharedDiagonalTwice() {
        int n = 8;
        int[] hits = new int[n * n];
        TriangleRaster r = TriangleRaster.pixels(n, n, EDGE_EPS);
        r.fill(0, 0, n, 0, n, n, (x, y, l0, l1, l2) -> hits[y * n + x]++);
        r.fill(0, 0, n, n, 0, n, (x, y, l0, l1, l2) -> hits[y * n + x]++);
        for (int y = 0; y < n; y++) {
            for (int x = 0; x < n; x++) assertEquals(x == y ? 2 : 1, hits[y * n + x], "pixel " + x + "," + y);
        }
    }

    @Test
    void barycentricCoordinatesReproduceTheSamplePointForEitherWinding() {
        double[] t = {1.3, 0.2, 9.7, 3.1, 4.4, 8.8};
        for (boolean flip : new boolean[] {false, true}) {
            double bx = flip ? t[4] : t[2], by = flip ? t[5] : t[3], cx = flip ? t[2] : t[4], cy = flip ? t[3] : t[5];
            int[] count = new int[1];
            new TriangleRaster(0, 20, 0, 20, TriangleRaster.LATTICE, 0).fill(t[0], t[1], bx, by, cx, cy, (x, y, l0, l1, l2) -> {
                assertEquals(x, l0 * t[0] + l1 * bx + l2 * cx, TOL_POSITION);
                assertEquals(y, l0 * t[1] + l1 * by + l2 * cy, TOL_POSITION);
                assertTrue(l0 >= 0 && l1 >= 0 && l2 >= 0);
                count[0]++;
            });
            assertTrue(count[0] > 20, "lattice points inside: " + count[0]);
        }
    }

    @Test
    void boundsClipAndDegenerateTrianglesVisitNothing() {
        List<int[]> seen = new ArrayList<>();
        TriangleRaster strip = new TriangleRaster(2, 3, 0, 100, TriangleRaster.PIXEL_CENTRES, 0);
        strip.fill(-50, -50, 50, -50, 0, 50, (x, y, l0, l1, l2) -> seen.add(new int[] {x, y}));
        assertTrue(!seen.isEmpty() && seen.stream().allMatch(p -> p[0] >= 2 && p[0] <= 3 && p[1] >= 0));
        TriangleRaster r = TriangleRaster.pixels(10, 10, EDGE_EPS);
        r.fill(1, 1, 5, 5, 9, 9, (x, y, l0, l1, l2) -> { throw new AssertionError("collinear"); });
        r.fill(1, 1, Double.NaN, 5, 9, 2, (x, y, l0, l1, l2) -> { throw new AssertionError("NaN"); });
        assertThrows(IllegalArgumentException.class, () -> new TriangleRaster(0, Integer.MAX_VALUE, 0, 1, 0, 0));
    }
}
