package org.facefit.linalg;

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
 * handed a permutation. SPD matrices use Cholesky (up-looking), others LU with partial pivoting.
 * Not thread-safe (the workspaces are shared).
 */
public final class SparseSolver {
    /** Which factorization to use. */
    public enum Kind { SPD, GENERAL }

    private int n = -1;
    private int[] perm, inv;
    private Kind kind;
    private LinearSolverSparse<DMatrixSparseCSC, DMatrixRMaj> solver;
    private DMatrixSparseCSC permuted;
    private int[] mapToPermuted;
    private DMatrixRMaj bw, xw;
    private DMatrixRMaj bMulti, xMulti;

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
        if (a.numRows != a.numCols) throw new IllegalArgumentException("matrix must be square, is " + a.numRows + " by " + a.numCols);
        if (!Ordering.isPermutation(permutation, a.numCols)) throw new IllegalArgumentException("not a permutation of 0.." + (a.numCols - 1));
        this.n = a.numCols;
        this.kind = kind;
        this.perm = permutation.clone();
        this.inv = Ordering.inverse(perm);
        buildPermuted(a);
        solver = kind == Kind.SPD ? LinearSolverFactory_DSCC.cholesky(FillReducing.NONE) : LinearSolverFactory_DSCC.lu(FillReducing.NONE);
        factor();
        bw = new DMatrixRMaj(n, 1);
        xw = new DMatrixRMaj(n, 1);
    }

    /**
     * Refactors after the values of A changed but not its pattern (same nonzero positions as at
     * {@link #precompute}); the ordering is kept, and for Cholesky the symbolic factorization too.
     */
    public void refactor(DMatrixSparseCSC a) {
        if (n < 0) throw new IllegalStateException("precompute first");
        if (a.numCols != n || a.nz_length != mapToPermuted.length) throw new IllegalArgumentException("pattern changed: precompute again");
        for (int p = 0; p < a.nz_length; p++) permuted.nz_values[mapToPermuted[p]] = a.nz_values[p];
        if (kind == Kind.SPD) {
            // same pattern: Cholesky's symbolic analysis (elimination tree, column counts) is kept
            solver.setStructureLocked(true);
        } else {
            solver = LinearSolverFactory_DSCC.lu(FillReducing.NONE); // pivoting: the structure may change
        }
        factor();
    }

    private void factor() {
        DMatrixSparseCSC copy = solver.modifiesA() ? permuted.copy() : permuted;
        if (!solver.setA(copy)) {
            throw new IllegalStateException(kind == Kind.SPD ? "Cholesky failed: matrix is not symmetric positive definite" : "LU failed: matrix is singular");
        }
    }

    private void buildPermuted(DMatrixSparseCSC a) {
        int[] count = new int[n + 1];
        for (int j = 0; j < n; j++) count[inv[j] + 1] += a.col_idx[j + 1] - a.col_idx[j];
        for (int j = 0; j < n; j++) count[j + 1] += count[j];
        permuted = new DMatrixSparseCSC(n, n, a.nz_length);
        permuted.nz_length = a.nz_length;
        System.arraycopy(count, 0, permuted.col_idx, 0, n + 1);
        int[] fill = java.util.Arrays.copyOf(count, n);
        mapToPermuted = new int[a.nz_length];
        // new column c = inv[j]; place entries then sort each column by row, keeping the map
        for (int j = 0; j < n; j++) {
            int c = inv[j];
            for (int p = a.col_idx[j]; p < a.col_idx[j + 1]; p++) {
                int q = fill[c]++;
                permuted.nz_rows[q] = inv[a.nz_rows[p]];
                permuted.nz_values[q] = a.nz_values[p];
                mapToPermuted[p] = q;
            }
        }
        // insertion sort per column (columns are short) with the inverse map kept in step
        int[] back = new int[a.nz_length];
        for (int p = 0; p < a.nz_length; p++) back[mapToPermuted[p]] = p;
        for (int c = 0; c < n; c++) {
            int s = permuted.col_idx[c], e = permuted.col_idx[c + 1];
            for (int i = s + 1; i < e; i++) {
                int r = permuted.nz_rows[i], b = back[i];
                double v = permuted.nz_values[i];
                int k = i - 1;
                while (k >= s && permuted.nz_rows[k] > r) {
                    permuted.nz_rows[k + 1] = permuted.nz_rows[k];
                    permuted.nz_values[k + 1] = permuted.nz_values[k];
                    back[k + 1] = back[k];
                    k--;
                }
                permuted.nz_rows[k + 1] = r;
                permuted.nz_values[k + 1] = v;
                back[k + 1] = b;
            }
        }
        for (int q = 0; q < a.nz_length; q++) mapToPermuted[back[q]] = q;
        permuted.indicesSorted = true;
    }

    /** Solves {@code A x = b} (length n each; b is not modified; x may not alias b). */
    public void solve(double[] b, double[] x) {
        check(b.length, x.length);
        double[] bd = bw.data;
        for (int i = 0; i < n; i++) bd[i] = b[perm[i]];
        solver.solve(bw, xw);
        double[] xd = xw.data;
        for (int i = 0; i < n; i++) x[perm[i]] = xd[i];
    }

    /** Solves for several right-hand sides: {@code b[k]} and {@code x[k]} are the k-th columns (length n). */
    public void solve(double[][] b, double[][] x) {
        if (b.length != x.length) throw new IllegalArgumentException(b.length + " right-hand sides but " + x.length + " solutions");
        int m = b.length;
        if (m == 0) return;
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
        Object d = solver.getDecomposition();
        if (d instanceof CholeskyUpLooking_DSCC c) return c.getL().nz_length;
        if (d instanceof LuUpLooking_DSCC lu) return (long) lu.getL().nz_length + lu.getU().nz_length;
        return -1;
    }
}
