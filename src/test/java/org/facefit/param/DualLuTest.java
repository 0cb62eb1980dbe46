package org.facefit.param;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.data.DMatrixSparseTriplet;
import org.ejml.ops.DConvertMatrixStruct;
import org.facefit.linalg.MinimumDegree;
import org.junit.jupiter.api.Test;

class DualLuTest {
    /** Residual of a direct solve of a well-conditioned system, relative to |b|. */
    static final double TOL_RESIDUAL = 1e-12;

    /**
     * A non-symmetric sparse matrix on a grid (the pattern of a mean-value system); with
     * {@code weakDiagonal} every 7th diagonal entry is small, so the LU has to pivot rows.
     */
    private static DMatrixSparseCSC grid(int w, long seed) { return grid(w, seed, false); }

    private static DMatrixSparseCSC grid(int w, long seed, boolean weakDiagonal) {
        Random r = new Random(seed);
        int n = w * w;
        DMatrixSparseTriplet t = new DMatrixSparseTriplet(n, n, 5 * n);
        for (int i = 0; i < w; i++) {
            for (int j = 0; j < w; j++) {
                int k = i * w + j;
                double sum = 0;
                int[][] nb = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
                for (int[] q : nb) {
                    if (q[0] < 0 || q[0] >= w || q[1] < 0 || q[1] >= w) continue;
                    double v = 0.2 + r.nextDouble();
                    t.addItem(k, q[0] * w + q[1], -v);
                    sum += v;
                }
                t.addItem(k, k, weakDiagonal && k % 7 == 0 ? 0.02 * sum : sum + 0.1 + 0.5 * r.nextDouble());
            }
        }
        return DConvertMatrixStruct.convert(t, (DMatrixSparseCSC) null);
    }

    private static void assertSolves(DMatrixSparseCSC a, DualLu lu, long seed) {
        int n = a.numCols;
        Random r = new Random(seed);
        double[] bu = new double[n], bv = new double[n], xu = new double[n], xv = new double[n];
        for (int i = 0; i < n; i++) { bu[i] = r.nextGaussian(); bv[i] = r.nextGaussian(); }
        lu.solve(bu, bv, xu, xv);
        double[] ru = bu.clone(), rv = bv.clone();
        for (int c = 0; c < n; c++) {
            for (int p = a.col_idx[c]; p < a.col_idx[c + 1]; p++) {
                ru[a.nz_rows[p]] -= a.nz_values[p] * xu[c];
                rv[a.nz_rows[p]] -= a.nz_values[p] * xv[c];
            }
        }
        double num = 0, den = 0;
        for (int i = 0; i < n; i++) { num += ru[i] * ru[i] + rv[i] * rv[i]; den += bu[i] * bu[i] + bv[i] * bv[i]; }
        assertTrue(Math.sqrt(num / den) < TOL_RESIDUAL, "relative residual " + Math.sqrt(num / den));
    }

    @Test
    void solvesBothRightHandSidesWithFillReducingOrdering() {
        DMatrixSparseCSC a = grid(30, 1);
        DualLu lu = new DualLu();
        lu.precompute(a, new MinimumDegree().order(a));
        assertSolves(a, lu, 2);
        assertTrue(lu.factorNonZeros() >= a.nz_length);
    }

    @Test
    void solvesWhenTheLuPivotsRows() {
        DMatrixSparseCSC a = grid(25, 5, true);
        DualLu lu = new DualLu();
        lu.precompute(a, new MinimumDegree().order(a));
        assertTrue(lu.pivoted(), "the test matrix should need row pivoting");
        assertSolves(a, lu, 6);
    }

    @Test
    void refactorAfterNewValues() {
        DMatrixSparseCSC a = grid(20, 3);
        DualLu lu = new DualLu();
        int[] perm = new int[a.numCols];
        for (int i = 0; i < perm.length; i++) perm[perm.length - 1 - i] = i;
        lu.precompute(a, perm);
        DMatrixSparseCSC b = a.copy();
        for (int p = 0; p < b.nz_length; p++) b.nz_values[p] *= 1 + 0.3 * Math.sin(p);
        lu.refactor(b);
        assertSolves(b, lu, 4);
        assertEquals(a.nz_length, b.nz_length);
    }
}
