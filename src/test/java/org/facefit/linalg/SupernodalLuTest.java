package org.facefit.linalg;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.data.DMatrixSparseTriplet;
import org.ejml.ops.DConvertMatrixStruct;
import org.junit.jupiter.api.Test;

class SupernodalLuTest {
    /** Relative residual ‖b − A x‖ / ‖b‖ a direct solve must reach. */
    static final double TOL_RESIDUAL = 1e-12;

    /** A grid Laplacian made unsymmetric: every off-diagonal scaled by its own random factor, rows dominant. */
    static DMatrixSparseCSC unsymmetricGrid(int nx, int ny, long seed) {
        int[] id = new int[nx * ny];
        for (int i = 0; i < id.length; i++) id[i] = i;
        DMatrixSparseCSC g = SparseSolverTest.grid(nx, ny, id);
        Random r = new Random(seed);
        double[] rowOff = new double[g.numRows];
        for (int j = 0; j < g.numCols; j++) {
            for (int q = g.col_idx[j]; q < g.col_idx[j + 1]; q++) {
                if (g.nz_rows[q] == j) continue;
                g.nz_values[q] *= 0.2 + r.nextDouble();
                rowOff[g.nz_rows[q]] += -g.nz_values[q];
            }
        }
        for (int j = 0; j < g.numCols; j++) {
            for (int q = g.col_idx[j]; q < g.col_idx[j + 1]; q++) if (g.nz_rows[q] == j) g.nz_values[q] = rowOff[j] + 1e-3;
        }
        return g;
    }

    private static double[] rhs(int n, long seed) {
        Random r = new Random(seed);
        double[] b = new double[n];
        for (int i = 0; i < n; i++) b[i] = r.nextGaussian();
        return b;
    }

    private static double[] solveBoth(SupernodalLu lu, double[] b, double[] c) {
        double[] x = b.clone(), y = c.clone();
        lu.solve(x, y);
        double[] z = c.clone();
        lu.solve(z);
        assertArrayEquals(y, z, 0, "one right-hand side alone gives the same as two together");
        return x;
    }

    @Test
    void solvesRandomUnsymmetricSystems() {
        for (long seed = 1; seed <= 4; seed++) {
            DMatrixSparseCSC a = SparseSolverTest.randomSystem(400, 3, false, seed);
            DMatrixSparseCSC b = new PermutedMatrix(a, new NestedDissection(16).order(a)).matrix();
            SupernodalLu lu = new SupernodalLu();
            lu.precompute(b);
            double[] rb = rhs(400, seed);
            double[] x = solveBoth(lu, rb, rhs(400, seed + 50));
            double res = SparseSolverTest.relativeResidual(b, x, rb);
            assertTrue(res < TOL_RESIDUAL, "residual " + res);
        }
    }

    @Test
    void gridUnderNestedDissectionMatchesTheUpLookingLuAndUsesBothThreadsAlike() {
        DMatrixSparseCSC a = unsymmetricGrid(90, 80, 3);
        DMatrixSparseCSC b = new PermutedMatrix(a, new NestedDissection().order(a)).matrix();
        SupernodalLu one = new SupernodalLu(1), two = new SupernodalLu(2);
        one.precompute(b);
        two.precompute(b);
        assertTrue(one.supernodes() < b.numCols / 2, one.supernodes() + " supernodes for " + b.numCols + " columns");
        SymmetricPatternLu ref = new SymmetricPatternLu();
        ref.precompute(b);
        double[] rb = rhs(b.numCols, 8);
        double[] x1 = rb.clone(), x2 = rb.clone(), xr = rb.clone();
        one.solve(x1);
        two.solve(x2);
        ref.solve(xr);
        assertArrayEquals(x1, x2, 0, "the thread count does not change a single bit");
        double scale = 0;
        for (double v : xr) scale = Math.max(scale, Math.abs(v));
        assertArrayEquals(xr, x1, 1e-11 * scale);
        assertTrue(SparseSolverTest.relativeResidual(b, x1, rb) < TOL_RESIDUAL);
    }

    @Test
    void largeFrontsSplitBetweenTwoThreadsGiveTheOneThreadFactor() {
        DMatrixSparseCSC a = unsymmetricGrid(220, 200, 11);
        DMatrixSparseCSC b = new PermutedMatrix(a, new NestedDissection().order(a)).matrix();
        SupernodalLu one = new SupernodalLu(1), two = new SupernodalLu(2);
        one.precompute(b);
        two.precompute(b);
        double[] rb = rhs(b.numCols, 12), rc = rhs(b.numCols, 13);
        double[] x1 = rb.clone(), y1 = rc.clone(), x2 = rb.clone(), y2 = rc.clone();
        one.solve(x1, y1);
        two.solve(x2, y2);
        assertArrayEquals(x1, x2, 0, "the thread count does not change a single bit");
        assertArrayEquals(y1, y2, 0);
        assertTrue(SparseSolverTest.relativeResidual(b, x2, rb) < TOL_RESIDUAL);
        assertTrue(SparseSolverTest.relativeResidual(b, y2, rc) < TOL_RESIDUAL);
    }

    @Test
    void blockSolveOfUnitLoadsAndDenseColumnsGivesThePairSolves() {
        DMatrixSparseCSC a = unsymmetricGrid(120, 110, 21);
        DMatrixSparseCSC b = new PermutedMatrix(a, new NestedDissection().order(a)).matrix();
        SupernodalLu lu = new SupernodalLu();
        lu.precompute(b);
        int n = b.numCols, m = 7;
        Random r = new Random(22);
        double[][] cols = new double[m][];
        for (int j = 0; j < m; j++) {
            // unit loads (one to three nonzeros, as the interior constraints' bumps) and dense columns
            cols[j] = j % 2 == 0 ? new double[n] : rhs(n, 30 + j);
            if (j % 2 == 0) for (int t = 0; t <= j % 3; t++) cols[j][r.nextInt(n)] = 1;
        }
        double[] block = new double[n * m];
        for (int i = 0; i < n; i++) for (int j = 0; j < m; j++) block[i * m + j] = cols[j][i];
        lu.solveBlock(block, m);
        for (int j = 0; j + 1 < m; j += 2) {
            double[] x = cols[j].clone(), y = cols[j + 1].clone();
            lu.solve(x, y);
            for (int i = 0; i < n; i++) {
                assertEquals(x[i], block[i * m + j], 0, "column " + j + " row " + i);
                assertEquals(y[i], block[i * m + j + 1], 0, "column " + (j + 1) + " row " + i);
            }
        }
        double[] last = cols[m - 1].clone();
        lu.solve(last);
        double[] got = new double[n];
        for (int i = 0; i < n; i++) got[i] = block[i * m + m - 1];
        assertArrayEquals(last, got, 0);
        assertTrue(SparseSolverTest.relativeResidual(b, got, cols[m - 1]) < TOL_RESIDUAL);
    }

    @Test
    void refactorWithNewValuesMatchesAFreshFactorization() {
        DMatrixSparseCSC a = unsymmetricGrid(40, 30, 5);
        SupernodalLu lu = new SupernodalLu();
        lu.precompute(a);
        DMatrixSparseCSC a2 = a.copy();
        Random r = new Random(5);
        for (int q = 0; q < a2.nz_length; q++) a2.nz_values[q] *= 0.5 + r.nextDouble() * 0.1;
        lu.refactor(a2);
        SupernodalLu fresh = new SupernodalLu();
        fresh.precompute(a2);
        double[] rb = rhs(a.numCols, 9), x = rb.clone(), y = rb.clone();
        lu.solve(x);
        fresh.solve(y);
        assertArrayEquals(y, x, 0);
        assertTrue(SparseSolverTest.relativeResidual(a2, x, rb) < TOL_RESIDUAL);
    }

    @Test
    void zeroPivotIsRefused() {
        DMatrixSparseTriplet t = new DMatrixSparseTriplet(2, 2, 4);
        t.addItem(0, 0, 0);
        t.addItem(0, 1, 1);
        t.addItem(1, 0, 1);
        t.addItem(1, 1, 1);
        DMatrixSparseCSC a = DConvertMatrixStruct.convert(t, (DMatrixSparseCSC) null);
        assertThrows(IllegalStateException.class, () -> new SupernodalLu().precompute(a));
    }
}
