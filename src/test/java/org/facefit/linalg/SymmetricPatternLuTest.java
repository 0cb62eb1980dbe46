package org.facefit.linalg;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Random;
import org.ejml.data.DMatrixRMaj;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.data.DMatrixSparseTriplet;
import org.ejml.dense.row.factory.LinearSolverFactory_DDRM;
import org.ejml.interfaces.linsol.LinearSolverDense;
import org.ejml.ops.DConvertMatrixStruct;
import org.ejml.sparse.csc.CommonOps_DSCC;
import org.junit.jupiter.api.Test;

class SymmetricPatternLuTest {
    /** Largest |x − x_dense| / ‖x_dense‖∞ between the sparse LU and a dense LU with pivoting. */
    static final double TOL_AGREEMENT = 1e-10;

    private static double[] rhs(int n, long seed) {
        Random r = new Random(seed);
        double[] b = new double[n];
        for (int i = 0; i < n; i++) b[i] = r.nextGaussian();
        return b;
    }

    private static double[] dense(DMatrixSparseCSC a, double[] b) {
        DMatrixRMaj d = DConvertMatrixStruct.convert(a, (DMatrixRMaj) null);
        LinearSolverDense<DMatrixRMaj> s = LinearSolverFactory_DDRM.lu(a.numCols);
        assertTrue(s.setA(d));
        DMatrixRMaj x = new DMatrixRMaj(a.numCols, 1);
        s.solve(new DMatrixRMaj(a.numCols, 1, true, b), x);
        return x.data;
    }

    private static void assertClose(double[] want, double[] got) {
        double scale = 0, err = 0;
        for (int i = 0; i < want.length; i++) {
            scale = Math.max(scale, Math.abs(want[i]));
            err = Math.max(err, Math.abs(want[i] - got[i]));
        }
        assertTrue(err <= TOL_AGREEMENT * scale, "max error " + err + " against |x|∞ " + scale);
    }

    @Test
    void agreesWithDenseLuOnUnsymmetricDiagonallyDominantSystems() {
        for (long seed = 1; seed <= 4; seed++) {
            DMatrixSparseCSC a = SparseSolverTest.randomSystem(300, 3, false, seed);
            SymmetricPatternLu lu = new SymmetricPatternLu();
            lu.precompute(a);
            double[] b = rhs(300, seed), c = rhs(300, seed + 100);
            double[] x = b.clone(), y = c.clone();
            lu.solve(x, y);
            assertClose(dense(a, b), x);
            assertClose(dense(a, c), y);
            double[] z = b.clone();
            lu.solve(z);
            assertClose(dense(a, b), z);
        }
    }

    @Test
    void structurallyUnsymmetricPatternIsCompletedByItsTranspose() {
        int n = 60;
        Random r = new Random(7);
        DMatrixSparseTriplet t = new DMatrixSparseTriplet(n, n, 4 * n);
        for (int i = 0; i < n; i++) {
            double off = 0;
            for (int k = 0; k < 2; k++) {
                int j = r.nextInt(n);
                if (j == i) continue;
                double v = r.nextDouble();
                t.addItem(i, j, -v); // (i, j) only: (j, i) usually absent
                off += v;
            }
            t.addItem(i, i, off + 0.5);
        }
        DMatrixSparseCSC a = DConvertMatrixStruct.convert(t, (DMatrixSparseCSC) null);
        CommonOps_DSCC.duplicatesAdd(a, null);
        SymmetricPatternLu lu = new SymmetricPatternLu();
        lu.precompute(a);
        double[] b = rhs(n, 3), x = b.clone();
        lu.solve(x);
        assertClose(dense(a, b), x);
    }

    @Test
    void refactorWithNewValuesMatchesAFreshFactorization() {
        DMatrixSparseCSC a = SparseSolverTest.randomSystem(200, 4, false, 11);
        SymmetricPatternLu lu = new SymmetricPatternLu();
        lu.precompute(a);
        DMatrixSparseCSC a2 = a.copy();
        Random r = new Random(5);
        for (int q = 0; q < a2.nz_length; q++) a2.nz_values[q] *= 0.5 + r.nextDouble() * 0.1;
        lu.refactor(a2);
        double[] b = rhs(200, 9), x = b.clone();
        lu.solve(x);
        assertClose(dense(a2, b), x);
    }

    @Test
    void zeroPivotIsRefused() {
        DMatrixSparseTriplet t = new DMatrixSparseTriplet(2, 2, 4);
        t.addItem(0, 0, 0);
        t.addItem(0, 1, 1);
        t.addItem(1, 0, 1);
        t.addItem(1, 1, 1);
        DMatrixSparseCSC a = DConvertMatrixStruct.convert(t, (DMatrixSparseCSC) null);
        assertThrows(IllegalStateException.class, () -> new SymmetricPatternLu().precompute(a));
        // SparseSolver takes the pivoting LU for it (not diagonally dominant) and still solves it
        SparseSolver s = new SparseSolver();
        s.precompute(a, Ordering.NATURAL, SparseSolver.Kind.GENERAL);
        double[] x = new double[2];
        s.solve(new double[] {1, 3}, x);
        assertEquals(2, x[0], 1e-12);
        assertEquals(1, x[1], 1e-12);
    }

    @Test
    void sparseSolverUsesItForDiagonallyDominantSystemsWithAnOrdering() {
        DMatrixSparseCSC a = SparseSolverTest.randomSystem(400, 3, false, 21);
        assertTrue(SparseSolver.diagonallyDominant(a));
        SparseSolver s = new SparseSolver();
        s.precompute(a, new MinimumDegree(), SparseSolver.Kind.GENERAL);
        double[] b = rhs(400, 4), x = new double[400];
        s.solve(b, x);
        assertClose(dense(a, b), x);
        double[][] xs = {new double[400], new double[400], new double[400]};
        s.solve(new double[][] {b, rhs(400, 5), rhs(400, 6)}, xs);
        assertClose(dense(a, b), xs[0]);
        assertClose(dense(a, rhs(400, 6)), xs[2]);
    }
}
