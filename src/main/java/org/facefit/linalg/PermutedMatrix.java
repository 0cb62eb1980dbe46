package org.facefit.linalg;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * A symmetrically permuted copy {@code B = P A Pᵀ} of a square CSC matrix, {@code B(i,j) = A(perm[i],
 * perm[j])}, with rows sorted in every column and a map from A's entries to B's, so that new values
 * of A (same pattern) are copied over without rebuilding B. The permutation step of
 * {@link SparseSolver} and of the two-column LU of the drag window.
 *
 * <p>Calling order: construct with A and the permutation, {@link #matrix()} to factor,
 * {@link #updateValues} after A's values changed.
 */
public final class PermutedMatrix {
    private final DMatrixSparseCSC permuted;
    private final int[] mapToPermuted;

    /**
     * @param a           the n by n matrix
     * @param permutation new index i = old {@code permutation[i]}; a permutation of 0..n-1
     * @throws IllegalArgumentException if A is not square or the permutation is not one of 0..n-1
     */
    public PermutedMatrix(DMatrixSparseCSC a, int[] permutation) {
        if (a.numRows != a.numCols) throw new IllegalArgumentException("matrix must be square, is " + a.numRows + " by " + a.numCols);
        int n = a.numCols;
        if (!Ordering.isPermutation(permutation, n)) throw new IllegalArgumentException("not a permutation of 0.." + (n - 1));
        int[] inv = Ordering.inverse(permutation);
        // column j of A becomes column inv[j]; each column's rows sorted, with the entry map kept
        int[] count = new int[n + 1];
        for (int j = 0; j < n; j++) count[inv[j] + 1] += a.col_idx[j + 1] - a.col_idx[j];
        for (int j = 0; j < n; j++) count[j + 1] += count[j];
        permuted = new DMatrixSparseCSC(n, n, a.nz_length);
        permuted.nz_length = a.nz_length;
        System.arraycopy(count, 0, permuted.col_idx, 0, n + 1);
        int[] fill = Arrays.copyOf(count, n);
        mapToPermuted = new int[a.nz_length];
        long[] key = new long[a.nz_length];
        for (int j = 0; j < n; j++) {
            int c = inv[j];
            for (int p = a.col_idx[j]; p < a.col_idx[j + 1]; p++) {
                int q = fill[c]++;
                key[q] = ((long) inv[a.nz_rows[p]] << 32) | p;
            }
        }
        for (int c = 0; c < n; c++) {
            int s = count[c], e = count[c + 1];
            Arrays.sort(key, s, e);
            for (int q = s; q < e; q++) {
                int p = (int) key[q];
                permuted.nz_rows[q] = (int) (key[q] >>> 32);
                permuted.nz_values[q] = a.nz_values[p];
                mapToPermuted[p] = q;
            }
        }
        permuted.indicesSorted = true;
    }

    /** B itself (not a copy): factor a copy of it where the factorization modifies its input. */
    public DMatrixSparseCSC matrix() { return permuted; }

    /**
     * Copies A's current values into B.
     *
     * @throws IllegalArgumentException if A's size or number of entries differ from the constructor's
     */
    public void updateValues(DMatrixSparseCSC a) {
        if (a.numCols != permuted.numCols || a.nz_length != mapToPermuted.length) throw new IllegalArgumentException(
                "pattern changed: precompute again");
        for (int p = 0; p < a.nz_length; p++) permuted.nz_values[mapToPermuted[p]] = a.nz_values[p];
    }
}
