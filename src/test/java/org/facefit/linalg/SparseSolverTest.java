package org.facefit.linalg;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Random;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.data.DMatrixSparseTriplet;
import org.ejml.ops.DConvertMatrixStruct;
import org.junit.jupiter.api.Test;

class SparseSolverTest {
    /** Relative residual ‖Ax − b‖ / ‖b‖ a direct solve must reach on well-conditioned systems. */
    static final double TOL_RELATIVE_RESIDUAL = 1e-9;

    /** Random sparse matrix with symmetric (spd) or independent (general) off-diagonals, diagonally dominant. */
    static DMatrixSparseCSC randomSystem(int n, int perRow, boolean spd, long seed) {
        Random r = new Random(seed);
        DMatrixSparseTriplet t = new DMatrixSparseTriplet(n, n, n * (2 * perRow + 1));
        double[] rowSum = new double[n];
        java.util.Set<Long> used = new java.util.HashSet<>();
        for (int i = 0; i < n; i++) {
            for (int k = 0; k < perRow; k++) {
                int j = r.nextInt(n);
                // no duplicate entries: the triplet conversion does not sum them
                if (j == i || !used.add((long) Math.min(i, j) * n + Math.max(i, j))) continue;
                double v = r.nextDouble() - 0.5;
                t.addItem(i, j, v);
                rowSum[i] += Math.abs(v);
                double w = spd ? v : r.nextDouble() - 0.5;
                t.addItem(j, i, w);
                rowSum[j] += Math.abs(w);
            }
        }
        for (int i = 0; i < n; i++) t.addItem(i, i, 2 * rowSum[i] + 1);
        return DConvertMatrixStruct.convert(t, (DMatrixSparseCSC) null);
    }

    /** The 5-point Laplacian plus identity on an nx by ny grid, unknowns in the given order. */
    static DMatrixSparseCSC grid(int nx, int ny, int[] label) {
        DMatrixSparseTriplet t = new DMatrixSparseTriplet(nx * ny, nx * ny, 5 * nx * ny);
        for (int y = 0; y < ny; y++) {
            for (int x = 0; x < nx; x++) {
                int i = label[y * nx + x];
                double d = 1;
                int[][] nb = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
                for (int[] q : nb) {
                    if (q[0] < 0 || q[1] < 0 || q[0] >= nx || q[1] >= ny) continue;
                    t.addItem(i, label[q[1] * nx + q[0]], -1);
                    d += 1;
                }
                t.addItem(i, i, d);
            }
        }
        return DConvertMatrixStruct.convert(t, (DMatrixSparseCSC) null);
    }

    static double relativeResidual(DMatrixSparseCSC a, double[] x, double[] b) {
        double[] ax = new double[b.length];
        for (int j = 0; j < a.numCols; j++) {
            for (int p = a.col_idx[j]; p < a.col_idx[j + 1]; p++) ax[a.nz_rows[p]] += a.nz_values[p] * x[j];
        }
        double num = 0, den = 0;
        for (int i = 0; i < b.length; i++) { num += (ax[i] - b[i]) * (ax[i] - b[i]); den += b[i] * b[i]; }
        return Math.sqrt(num / den);
    }

    static double[] gridCoords(int nx, int ny, int[] label) {
        double[] c = new double[2 * nx * ny];
        for (int y = 0; y < ny; y++) for (int x = 0; x < nx; x++) {
            c[2 * label[y * nx + x]] = x;
            c[2 * label[y * nx + x] + 1] = y;
        }
        return c;
    }

    static int[] shuffled(int n, long seed) {
        int[] p = new int[n];
        for (int i = 0; i < n; i++) p[i] = i;
        Random r = new Random(seed);
        for (int i = n - 1; i > 0; i--) { int j = r.nextInt(i + 1); int t = p[i]; p[i] = p[j]; p[j] = t; }
        return p;
    }

    private static List<Ordering> orderings(double[] coords) {
        return List.of(Ordering.NATURAL, new ReverseCuthillMcKee(), new MinimumDegree(), new GeometricNestedDissection(coords, 2));
    }

    @Test
    void solvesRandomSpdAndGeneralSystemsUnderEveryOrdering() {
        int n = 400;
        double[] coords = new double[2 * n];
        Random r = new Random(3);
        for (int i = 0; i < coords.length; i++) coords[i] = r.nextDouble();
        for (boolean spd : new boolean[] {true, false}) {
            DMatrixSparseCSC a = randomSystem(n, 3, spd, spd ? 1 : 2);
            double[] b = new double[n];
            for (int i = 0; i < n; i++) b[i] = r.nextGaussian();
            for (Ordering o : orderings(coords)) {
                SparseSolver s = new SparseSolver();
                s.precompute(a, o, spd ? SparseSolver.Kind.SPD : SparseSolver.Kind.GENERAL);
                double[] x = new double[n];
                s.solve(b, x);
                double res = relativeResidual(a, x, b);
                assertTrue(res < TOL_RELATIVE_RESIDUAL, o.getClass().getSimpleName() + " spd=" + spd + " residual " + res);
                // several right-hand sides at once give the same answers
                double[][] bb = {b, x};
                double[][] xx = {new double[n], new double[n]};
                s.solve(bb, xx);
                assertTrue(relativeResidual(a, xx[0], b) < TOL_RELATIVE_RESIDUAL);
                assertTrue(relativeResidual(a, xx[1], x) < TOL_RELATIVE_RESIDUAL);
            }
        }
    }

    @Test
    void orderingsArePermutations() {
        int nx = 23, ny = 17;
        int[] label = shuffled(nx * ny, 5);
        DMatrixSparseCSC a = grid(nx, ny, label);
        for (Ordering o : orderings(gridCoords(nx, ny, label))) {
            assertTrue(Ordering.isPermutation(o.order(a), nx * ny), o.getClass().getSimpleName());
        }
        DMatrixSparseCSC r = randomSystem(300, 4, false, 9);
        assertTrue(Ordering.isPermutation(new MinimumDegree().order(r), 300));
        assertTrue(Ordering.isPermutation(new ReverseCuthillMcKee().order(r), 300));
    }

    @Test
    void nestedDissectionBeatsNaturalFillOnAGrid() {
        int nx = 40, ny = 40;
        int[] identity = new int[nx * ny];
        for (int i = 0; i < identity.length; i++) identity[i] = i;
        DMatrixSparseCSC a = grid(nx, ny, identity);
        long natural = fill(a, Ordering.NATURAL);
        long nd = fill(a, new GeometricNestedDissection(gridCoords(nx, ny, identity), 2));
        long md = fill(a, new MinimumDegree());
        assertTrue(nd < natural, "nested dissection " + nd + " vs natural " + natural);
        assertTrue(md < natural, "minimum degree " + md + " vs natural " + natural);
        // scanner order: shuffled unknowns are far worse unordered, and each ordering repairs it
        int[] label = shuffled(nx * ny, 11);
        DMatrixSparseCSC s = grid(nx, ny, label);
        long shuffledNatural = fill(s, Ordering.NATURAL);
        assertTrue(fill(s, new ReverseCuthillMcKee()) < shuffledNatural / 4);
        assertTrue(fill(s, new MinimumDegree()) < shuffledNatural / 4);
        assertTrue(fill(s, new GeometricNestedDissection(gridCoords(nx, ny, label), 2)) < shuffledNatural / 4);
    }

    @Test
    void refactorKeepsOrderingAndSolvesNewValues() {
        int n = 200;
        DMatrixSparseCSC a = randomSystem(n, 3, true, 4);
        SparseSolver s = new SparseSolver();
        s.precompute(a, new MinimumDegree(), SparseSolver.Kind.SPD);
        DMatrixSparseCSC a2 = a.copy();
        for (int p = 0; p < a2.nz_length; p++) a2.nz_values[p] *= 1.5;
        s.refactor(a2);
        double[] b = new double[n];
        for (int i = 0; i < n; i++) b[i] = Math.sin(i);
        double[] x = new double[n];
        s.solve(b, x);
        assertTrue(relativeResidual(a2, x, b) < TOL_RELATIVE_RESIDUAL);
        assertEquals(n, s.size());
    }

    @Test
    void blockSolveGivesTheColumnByColumnSolveOfADominantSystem() {
        DMatrixSparseCSC a = SupernodalLuTest.unsymmetricGrid(60, 50, 7);
        SparseSolver s = new SparseSolver();
        s.precompute(a, new NestedDissection(), SparseSolver.Kind.GENERAL);
        int n = a.numCols;
        for (int m : new int[] {1, 2, 5}) {
            double[][] b = new double[m][n], x = new double[m][n], y = new double[m][n];
            for (int k = 0; k < m; k++) {
                b[k][(k * 997) % n] = 1;
                if (k % 2 == 1) for (int i = 0; i < n; i++) b[k][i] += Math.cos(i + k);
            }
            s.solveBlock(b, x);
            for (int k = 0; k < m; k++) {
                s.solve(b[k], y[k]);
                assertArrayEquals(y[k], x[k], 0, m + " right-hand sides, column " + k);
                assertTrue(relativeResidual(a, x[k], b[k]) < TOL_RELATIVE_RESIDUAL);
            }
        }
    }

    private static long fill(DMatrixSparseCSC a, Ordering o) {
        SparseSolver s = new SparseSolver();
        s.precompute(a, o, SparseSolver.Kind.SPD);
        return s.factorNonZeros();
    }
}
