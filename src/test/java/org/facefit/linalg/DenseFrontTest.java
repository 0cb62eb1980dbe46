package org.facefit.linalg;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.junit.jupiter.api.Test;

class DenseFrontTest {
    /** Relative error of L U against the front's pivot columns and rows. */
    static final double TOL_PRODUCT = 1e-12;

    /** A row diagonally dominant m by m front with random entries, row-major. */
    static double[] front(int m, long seed) {
        Random r = new Random(seed);
        double[] f = new double[m * m];
        for (int i = 0; i < m; i++) {
            double s = 0;
            for (int j = 0; j < m; j++) {
                if (i == j) continue;
                f[i * m + j] = r.nextDouble() - 0.7;
                s += Math.abs(f[i * m + j]);
            }
            f[i * m + i] = s + 0.5;
        }
        return f;
    }

    @Test
    void partialLuReproducesThePivotRowsAndColumnsAndTheSchurComplement() {
        // sizes around the block of 32 pivots and the blocks of four rows by two pivots
        int[][] cases = {{1, 1}, {7, 3}, {45, 45}, {70, 33}, {129, 64}, {301, 97}};
        for (int[] c : cases) {
            int m = c[0], k = c[1];
            double[] a = front(m, m + k), f = a.clone();
            DenseFront.factor(f, m, k, 1e-300, 0, m > 100);
            double scale = 0;
            for (double v : a) scale = Math.max(scale, Math.abs(v));
            for (int i = 0; i < m; i++) {
                for (int j = 0; j < m; j++) {
                    // (L U)(i, j) over the pivots below min(i, j, k), plus the Schur complement when both are past k
                    double s = 0;
                    int top = Math.min(Math.min(i, j) + 1, k);
                    for (int p = 0; p < top; p++) {
                        double l = p == i ? 1 : f[i * m + p];
                        s += l * f[p * m + j];
                    }
                    if (i >= k && j >= k) s += f[i * m + j];
                    assertEquals(a[i * m + j], s, TOL_PRODUCT * scale, "front " + m + "/" + k + " at " + i + "," + j);
                }
            }
        }
    }

    @Test
    void twoThreadsDoTheSameArithmetic() {
        int m = 263, k = 150;
        double[] a = front(m, 4);
        double[] one = a.clone(), two = a.clone();
        DenseFront.factor(one, m, k, 1e-300, 0, false);
        DenseFront.factor(two, m, k, 1e-300, 0, true);
        assertArrayEquals(one, two, 0, "splitting the rows between two threads changes no bit");
    }

    @Test
    void tinyPivotNamesItsRow() {
        double[] f = front(40, 2);
        f[5 * 40 + 5] = 0;
        for (int j = 0; j < 5; j++) f[5 * 40 + j] = 0;
        IllegalStateException e = assertThrows(IllegalStateException.class, () -> DenseFront.factor(f, 40, 40, 1e-9, 100));
        assertTrue(e.getMessage().contains("row 105"), e.getMessage());
    }
}
