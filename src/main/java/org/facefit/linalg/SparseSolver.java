package org.facefit.linalg;

import java.util.stream.IntStream;
import org.ejml.data.DMatrixRMaj;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.interfaces.linsol.LinearSolverSparse;
import org.ejml.sparse.FillReducing;
import org.ejml.sparse.csc.decomposition.chol.CholeskyUpLooking_DSCC;
import org.ejml.sparse.csc.decomposition.lu.LuUpLooking_DSCC;
import org.ejml.sparse.csc.factory.LinearSolverFactory_DSCC;

/**
 * Direct sparse solver for {@code A x = b} with a fill-reducing ordering applied here.
 *
 * <p>Calling order: 1. {@link #precompute} (orders and factors, the expensive part), 2.
 * {@link #solve} as often as needed (two triangular solves, no allocation), 3. optionally
 * {@link #refactor} when the values of A change but not its pattern (keeps the ordering).
 *
 * <p>The ordering is applied symmetrically, {@code B = P A Pᵀ} with {@code B(i,j) = A(perm[i],
 * perm[j])}, and B is factored by EJML with {@code FillReducing.NONE}: EJML has no fill-reducing
 * ordering of its own and its permutation path has a known bug (EJML issue 207), so it is never
 * handed a permutation. SPD matrices use Cholesky (up-looking). Other matrices that are row or
 * column diagonally dominant (convex combination maps) use {@link SupernodalLu}, LU without
 * pivoting whose symbolic analysis is kept by {@link #refactor}; the rest EJML's LU with partial
 * pivoting. Not thread-safe (the workspaces are shared).
 */
public final class SparseSolver {
    /** Which factorization to use. */
    public enum Kind { SPD, GENERAL }

    private int n = -1;
    private int[] perm;
    private Kind kind;
    private LinearSolverSparse<DMatrixSparseCSC, DMatrixRMaj> solver;
    private PermutedMatrix permuted;
    private DMatrixRMaj bw, xw;
    private DMatrixRMaj bMulti, xMulti;
    private SupernodalLu noPivot;

    /** Orders A with {@code ordering}, then factors it (see {@link #precompute(DMatrixSparseCSC, int[], Kind)}). */
    public void precompute(DMatrixSparseCSC a, Ordering ordering, Kind kind) {
        precompute(a, ordering.order(a), kind);
    }

    /**
     * Permutes the n by n matrix A symmetrically by {@code permutation} (see {@link Ordering}) and
     * factors it.
     *
     * @throws IllegalArgumentException if A is not square or the permutation is not one of 0..n-1
     * @throws IllegalStateException if the factorization fails (A singular, or not SPD for Kind.SPD)
     */
    public void precompute(DMatrixSparseCSC a, int[] permutation, Kind kind) {
        permuted = new PermutedMatrix(a, permutation);
        this.n = a.numCols;
        this.kind = kind;
        this.perm = permutation.clone();
        noPivot = null;
        solver = null;
        if (kind == Kind.GENERAL && diagonallyDominant(permuted.matrix())) {
            SupernodalLu lu = new SupernodalLu();
            try {
                lu.precompute(permuted.matrix());
                noPivot = lu;
            } catch (IllegalStateException e) {
                noPivot = null; // a tiny pivot: factor with pivoting below
            }
        }
        if (noPivot == null) {
            solver = kind == Kind.SPD ? LinearSolverFactory_DSCC.cholesky(FillReducing.NONE)
                    : LinearSolverFactory_DSCC.lu(FillReducing.NONE);
            factor();
        }
        bw = new DMatrixRMaj(n, 1);
        xw = new DMatrixRMaj(n, 1);
    }

    /**
     * Refactors after the values of A changed but not its pattern (same nonzero positions as at
     * {@link #precompute}); the ordering is kept, and for Cholesky the symbolic factorization too.
     */
    public void refactor(DMatrixSparseCSC a) {
        if (n < 0) throw new IllegalStateException("precompute first");
        permuted.updateValues(a);
        if (noPivot != null) {
            try {
                noPivot.refactor(permuted.matrix());
                return;
            } catch (IllegalStateException e) {
                noPivot = null;
                solver = LinearSolverFactory_DSCC.lu(FillReducing.NONE);
                factor();
                return;
            }
        }
        if (kind == Kind.SPD) {
            // same pattern: Cholesky's symbolic analysis (elimination tree, column counts) is kept
            solver.setStructureLocked(true);
        } else {
            solver = LinearSolverFactory_DSCC.lu(FillReducing.NONE); // pivoting: the structure may change
        }
        factor();
    }

    /** Whether every diagonal entry is nonzero and A is weakly diagonally dominant by rows or by columns. */
    static boolean diagonallyDominant(DMatrixSparseCSC b) {
        int n = b.numCols;
        double[] rowOff = new double[n], diag = new double[n];
        boolean byColumns = true;
        for (int j = 0; j < n; j++) {
            double off = 0;
            for (int q = b.col_idx[j]; q < b.col_idx[j + 1]; q++) {
                int i = b.nz_rows[q];
                double v = Math.abs(b.nz_values[q]);
                if (i == j) diag[j] += v;
                else { off += v; rowOff[i] += v; }
            }
            if (off > diag[j]) byColumns = false;
        }
        boolean byRows = true;
        for (int i = 0; i < n; i++) {
            if (!(diag[i] > 0)) return false;
            if (rowOff[i] > diag[i] * (1 + 1e-12)) byRows = false;
        }
        return byRows || byColumns;
    }

    private void factor() {
        DMatrixSparseCSC b = permuted.matrix();
        DMatrixSparseCSC copy = solver.modifiesA() ? b.copy() : b;
        if (!solver.setA(copy)) {
            throw new IllegalStateException(kind == Kind.SPD ? "Cholesky failed: matrix is not symmetric positive definite"
                    : "LU failed: matrix is singular");
        }
    }

    /** Solves {@code A x = b} (length n each; b is not modified; x may not alias b). */
    public void solve(double[] b, double[] x) {
        check(b.length, x.length);
        double[] bd = bw.data;
        for (int i = 0; i < n; i++) bd[i] = b[perm[i]];
        if (noPivot != null) {
            noPivot.solve(bd);
            for (int i = 0; i < n; i++) x[perm[i]] = bd[i];
            return;
        }
        solver.solve(bw, xw);
        double[] xd = xw.data;
        for (int i = 0; i < n; i++) x[perm[i]] = xd[i];
    }

    /** Solves for several right-hand sides: {@code b[k]} and {@code x[k]} are the k-th columns (length n). */
    public void solve(double[][] b, double[][] x) {
        if (b.length != x.length) throw new IllegalArgumentException(b.length + " right-hand sides but " + x.length + " solutions");
        int m = b.length;
        if (m == 0) return;
        if (noPivot != null) {
            solveNoPivot(b, x);
            return;
        }
        if (bMulti == null || bMulti.numCols != m || bMulti.numRows != n) {
            bMulti = new DMatrixRMaj(n, m);
            xMulti = new DMatrixRMaj(n, m);
        }
        for (int k = 0; k < m; k++) {
            check(b[k].length, x[k].length);
            for (int i = 0; i < n; i++) bMulti.data[i * m + k] = b[k][perm[i]];
        }
        solver.solve(bMulti, xMulti);
        for (int k = 0; k < m; k++) for (int i = 0; i < n; i++) x[k][perm[i]] = xMulti.data[i * m + k];
    }

    /**
     * As {@link #solve(double[][], double[][])}, with the factor of a pivot-free LU read once per
     * group of right-hand sides instead of once per pair ({@link SupernodalLu#solveBlock}; sparse
     * right-hand sides skip the supernodes off their paths in the forward pass): the columns in two
     * halves, one per thread of the current pool when the machine has two cores. Same arithmetic per
     * column as {@link #solve(double[][], double[][])}, so the same x (the sign of an exact zero aside).
     */
    public void solveBlock(double[][] b, double[][] x) {
        if (b.length != x.length) throw new IllegalArgumentException(b.length + " right-hand sides but " + x.length + " solutions");
        if (noPivot == null || b.length < 2) { solve(b, x); return; }
        for (int k = 0; k < b.length; k++) check(b[k].length, x[k].length);
        int parts = Jobs.parallel() ? 2 : 1, m = b.length;
        IntStream range = IntStream.range(0, parts);
        (parts > 1 ? range.parallel() : range).forEach(h -> {
            int k0 = h * m / parts, k1 = (h + 1) * m / parts, w = k1 - k0;
            double[] block = new double[n * w];
            for (int i = 0; i < n; i++) {
                int pi = perm[i], o = i * w;
                for (int j = 0; j < w; j++) block[o + j] = b[k0 + j][pi];
            }
            noPivot.solveBlock(block, w);
            for (int i = 0; i < n; i++) {
                int pi = perm[i], o = i * w;
                for (int j = 0; j < w; j++) x[k0 + j][pi] = block[o + j];
            }
        });
    }

    private void solveNoPivot(double[][] b, double[][] x) {
        int k = 0;
        for (; k + 1 < b.length; k += 2) {
            check(b[k].length, x[k].length);
            check(b[k + 1].length, x[k + 1].length);
            double[] b0 = bw.data, b1 = xw.data;
            for (int i = 0; i < n; i++) { b0[i] = b[k][perm[i]]; b1[i] = b[k + 1][perm[i]]; }
            noPivot.solve(b0, b1);
            for (int i = 0; i < n; i++) { x[k][perm[i]] = b0[i]; x[k + 1][perm[i]] = b1[i]; }
        }
        if (k < b.length) solve(b[k], x[k]);
    }

    private void check(int bl, int xl) {
        if (n < 0) throw new IllegalStateException("precompute first");
        if (bl != n || xl != n) throw new IllegalArgumentException("expected vectors of length " + n + ", got " + bl + " and " + xl);
    }

    /** Size n of the system. */
    public int size() { return n; }

    /** The permutation in use (a copy). */
    public int[] permutation() { return perm.clone(); }

    /** Nonzeros of the factor: L for Cholesky, L + U for LU (the fill, for benchmarks). */
    public long factorNonZeros() {
        if (n < 0) throw new IllegalStateException("precompute first");
        if (noPivot != null) return noPivot.nonZeros();
        Object d = solver.getDecomposition();
        if (d instanceof CholeskyUpLooking_DSCC c) return c.getL().nz_length;
        if (d instanceof LuUpLooking_DSCC lu) return (long) lu.getL().nz_length + lu.getU().nz_length;
        return -1;
    }
}
