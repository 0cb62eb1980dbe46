package org.facefit.linalg;

import org.ejml.data.DMatrixSparseCSC;

/**
 * A fill-reducing ordering of the unknowns of a square sparse matrix, computed from the pattern of
 * {@code A + Aᵀ} (values and the diagonal are ignored).
 *
 * <p>The result is a permutation {@code perm} of {@code 0..n-1} with {@code perm[k]} = the original
 * index of the unknown that comes k-th in the new order; {@link SparseSolver} factors
 * {@code B = P A Pᵀ}, {@code B(i, j) = A(perm[i], perm[j])}.
 */
public interface Ordering {
    /** The pattern of {@code A + Aᵀ} of the n by n matrix A → a permutation of length n. */
    int[] order(DMatrixSparseCSC a);

    /** The identity: keeps the unknowns as they are. */
    Ordering NATURAL = a -> {
        int[] p = new int[a.numCols];
        for (int i = 0; i < p.length; i++) p[i] = i;
        return p;
    };

    /** Whether {@code p} is a permutation of {@code 0..n-1}. */
    static boolean isPermutation(int[] p, int n) {
        if (p == null || p.length != n) return false;
        boolean[] seen = new boolean[n];
        for (int v : p) {
            if (v < 0 || v >= n || seen[v]) return false;
            seen[v] = true;
        }
        return true;
    }

    /** The inverse permutation: {@code inv[perm[k]] = k}. */
    static int[] inverse(int[] perm) {
        int[] inv = new int[perm.length];
        for (int k = 0; k < perm.length; k++) inv[perm[k]] = k;
        return inv;
    }
}
