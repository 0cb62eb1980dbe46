package org.facefit.param;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;
import org.ejml.sparse.csc.decomposition.lu.LuUpLooking_DSCC;
import org.facefit.linalg.PermutedMatrix;

/**
 * Sparse LU (EJML's up-looking LU with row pivoting, on a symmetrically permuted copy of A) whose
 * solve treats two right-hand sides at once — the u and v of a flattening — in one forward and one
 * backward pass over the factors, instead of two passes per coordinate: the solve is bound by
 * reading L and U. Used for the drag window ({@link LocalReflattener}), solved several times per
 * drag frame.
 *
 * <p>Calling order: {@link #precompute} (pattern, permutation, factor), {@link #refactor} after the
 * values changed (same pattern), {@link #solve} as often as needed.
 */
final class DualLu {
    private int n = -1;
    private int[] perm;
    private PermutedMatrix permuted;
    private int[] pinv, lp, li, up, ui, ldiag, udiag;
    private double[] lx, ux, y;
    private long factorNonZeros;

    /** Permutes A symmetrically by {@code permutation} (new index i = old perm[i], see {@link PermutedMatrix}) and factors it. */
    void precompute(DMatrixSparseCSC a, int[] permutation) {
        permuted = new PermutedMatrix(a, permutation);
        n = a.numCols;
        perm = permutation.clone();
        y = new double[2 * n];
        factor();
    }

    /** Refactors after A's values changed (same pattern as at {@link #precompute}). */
    void refactor(DMatrixSparseCSC a) {
        if (n < 0) throw new IllegalStateException("precompute first");
        permuted.updateValues(a);
        factor();
    }

    private void factor() {
        LuUpLooking_DSCC lu = new LuUpLooking_DSCC(null);
        if (!lu.decompose(permuted.matrix().copy())) throw new IllegalStateException("LU failed: matrix is singular");
        DMatrixSparseCSC l = lu.getL(), u = lu.getU();
        pinv = lu.getPinv().clone();
        lp = Arrays.copyOf(l.col_idx, n + 1); li = Arrays.copyOf(l.nz_rows, l.nz_length); lx = Arrays.copyOf(l.nz_values, l.nz_length);
        up = Arrays.copyOf(u.col_idx, n + 1); ui = Arrays.copyOf(u.nz_rows, u.nz_length); ux = Arrays.copyOf(u.nz_values, u.nz_length);
        ldiag = diagonal(lp, li);
        udiag = diagonal(up, ui);
        factorNonZeros = (long) l.nz_length + u.nz_length;
    }

    private int[] diagonal(int[] cp, int[] ri) {
        int[] d = new int[n];
        for (int j = 0; j < n; j++) {
            d[j] = -1;
            for (int q = cp[j]; q < cp[j + 1]; q++) if (ri[q] == j) { d[j] = q; break; }
            if (d[j] < 0) throw new IllegalStateException("LU factor has no diagonal entry in column " + j);
        }
        return d;
    }

    /** Solves A [xu xv] = [bu bv] (length n each; b not modified; x may not alias b). */
    void solve(double[] bu, double[] bv, double[] xu, double[] xv) {
        if (n < 0) throw new IllegalStateException("precompute first");
        double[] y = this.y;
        // permuted system: b'[i] = b[perm[i]]; row pivoting: y[pinv[i]] = b'[i]
        for (int i = 0; i < n; i++) {
            int k = 2 * pinv[i], o = perm[i];
            y[k] = bu[o];
            y[k + 1] = bv[o];
        }
        for (int j = 0; j < n; j++) {
            int dj = ldiag[j];
            double inv = 1 / lx[dj];
            double y0 = y[2 * j] * inv, y1 = y[2 * j + 1] * inv;
            y[2 * j] = y0;
            y[2 * j + 1] = y1;
            for (int q = lp[j]; q < lp[j + 1]; q++) {
                if (q == dj) continue;
                int r = 2 * li[q];
                double l = lx[q];
                y[r] -= l * y0;
                y[r + 1] -= l * y1;
            }
        }
        for (int j = n - 1; j >= 0; j--) {
            int dj = udiag[j];
            double inv = 1 / ux[dj];
            double y0 = y[2 * j] * inv, y1 = y[2 * j + 1] * inv;
            y[2 * j] = y0;
            y[2 * j + 1] = y1;
            for (int q = up[j]; q < up[j + 1]; q++) {
                if (q == dj) continue;
                int r = 2 * ui[q];
                double v = ux[q];
                y[r] -= v * y0;
                y[r + 1] -= v * y1;
            }
        }
        for (int i = 0; i < n; i++) {
            int o = perm[i];
            xu[o] = y[2 * i];
            xv[o] = y[2 * i + 1];
        }
    }

    /** Whether the last factorization swapped rows (for tests). */
    boolean pivoted() {
        for (int i = 0; i < n; i++) if (pinv[i] != i) return true;
        return false;
    }

    /** Nonzeros of L + U. */
    long factorNonZeros() { return factorNonZeros; }
}
