package org.facefit.linalg;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.data.DMatrixSparseTriplet;
import org.ejml.ops.DConvertMatrixStruct;
import org.junit.jupiter.api.Test;

class MultigridSolverTest {
    /** Multigrid solution against the direct one, relative to the largest |x| (residual 1e-12 on a well-conditioned grid). */
    static final double TOL_AGREE = 1e-9;

    /**
     * A non-symmetric M-matrix like a convex-combination map on an m by m grid: every row the
     * diagonal Σ w minus random positive weights w to its four neighbours, the grid's border tied
     * to fixed values (their weights on the diagonal only).
     */
    static DMatrixSparseCSC grid(int m, long seed, double scale) {
        Random rnd = new Random(seed);
        int n = m * m;
        DMatrixSparseTriplet t = new DMatrixSparseTriplet(n, n, 5 * n);
        for (int i = 0; i < m; i++) {
            for (int j = 0; j < m; j++) {
                int k = i * m + j;
                double diag = 0;
                int[][] nb = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
                for (int[] q : nb) {
                    double w = scale * (0.5 + rnd.nextDouble());
                    diag += w;
                    if (q[0] >= 0 && q[0] < m && q[1] >= 0 && q[1] < m) t.addItem(k, q[0] * m + q[1], -w);
                }
                t.addItem(k, k, diag);
            }
        }
        return DConvertMatrixStruct.convert(t, (DMatrixSparseCSC) null);
    }

    private static double[] rhs(int n, long seed) {
        Random rnd = new Random(seed);
        double[] b = new double[n];
        for (int i = 0; i < n; i++) b[i] = rnd.nextDouble() - 0.5;
        return b;
    }

    private static double residual(DMatrixSparseCSC a, double[] b, double[] x) {
        double[] r = b.clone();
        for (int j = 0; j < a.numCols; j++) {
            for (int q = a.col_idx[j]; q < a.col_idx[j + 1]; q++) r[a.nz_rows[q]] -= a.nz_values[q] * x[j];
        }
        double num = 0, den = 0;
        for (int i = 0; i < b.length; i++) { num += r[i] * r[i]; den += b[i] * b[i]; }
        return Math.sqrt(num / den);
    }

    @Test
    void agreesWithTheDirectSolveOnSeveralLevels() {
        DMatrixSparseCSC a = grid(70, 1, 1);
        int n = a.numCols;
        double[] b0 = rhs(n, 2), b1 = rhs(n, 3);
        MultigridSolver mg = new MultigridSolver().tolerance(1e-12);
        mg.precompute(a);
        assertTrue(mg.levels() >= 3, "levels " + mg.levels());
        assertTrue(mg.levelSize(mg.levels() - 1) <= SmoothedAggregation.COARSEST);
        double[] x0 = new double[n], x1 = new double[n];
        assertTrue(mg.solve(new double[][] {b0, b1}, new double[][] {x0, x1}), "residual " + mg.lastResidual());
        assertTrue(residual(a, b0, x0) <= 1e-12 && residual(a, b1, x1) <= 1e-12);
        SparseSolver direct = new SparseSolver();
        direct.precompute(a, new NestedDissection(), SparseSolver.Kind.GENERAL);
        double[] d0 = new double[n], d1 = new double[n];
        direct.solve(b0, d0);
        direct.solve(b1, d1);
        double scale = 0, diff = 0;
        for (int i = 0; i < n; i++) {
            scale = Math.max(scale, Math.max(Math.abs(d0[i]), Math.abs(d1[i])));
            diff = Math.max(diff, Math.max(Math.abs(x0[i] - d0[i]), Math.abs(x1[i] - d1[i])));
        }
        assertTrue(diff <= TOL_AGREE * scale, "max |x − x_direct| " + diff + " of " + scale);
    }

    @Test
    void aSolutionAsTheStartNeedsNoIteration() {
        DMatrixSparseCSC a = grid(40, 4, 3);
        double[] b = rhs(a.numCols, 5), x = new double[a.numCols];
        MultigridSolver mg = new MultigridSolver();
        mg.precompute(a);
        mg.solve(new double[][] {b}, new double[][] {x});
        assertTrue(mg.lastIterations() > 0);
        mg.solve(new double[][] {b}, new double[][] {x});
        assertEquals(0, mg.lastIterations());
    }

    @Test
    void newValuesIterateWithTheOldHierarchy() {
        DMatrixSparseCSC a = grid(50, 6, 1), changed = grid(50, 7, 1);
        double[] b = rhs(a.numCols, 8), x = new double[a.numCols];
        MultigridSolver mg = new MultigridSolver();
        mg.precompute(a);
        mg.update(changed);
        assertTrue(mg.solve(new double[][] {b}, new double[][] {x}));
        assertTrue(residual(changed, b, x) <= mg.tolerance(), "residual " + residual(changed, b, x));
    }

    @Test
    void aSmallSystemIsOneLevelSolvedDirectly() {
        DMatrixSparseCSC a = grid(10, 9, 1);
        double[] b = rhs(a.numCols, 10), x = new double[a.numCols];
        MultigridSolver mg = new MultigridSolver().tolerance(1e-13);
        mg.precompute(a);
        assertEquals(1, mg.levels());
        assertTrue(mg.solve(new double[][] {b}, new double[][] {x}));
        assertTrue(mg.lastIterations() <= 2, "iterations " + mg.lastIterations());
    }
}
