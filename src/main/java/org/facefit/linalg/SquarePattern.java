package org.facefit.linalg;

import java.util.Arrays;
import org.ejml.data.DMatrixSparseCSC;

/**
 * The patterns the sparse LU factorizations ({@link SupernodalLu}, {@link SymmetricPatternLu})
 * analyse, computed once from a square CSC matrix A: A's own pattern ({@link #ap}, {@link #ai}),
 * its transpose's ({@link #tp}, {@link #ti}, with {@link #tPos} the index into A's values of every
 * transposed entry), and {@code pattern(A + Aᵀ)} with both triangles ({@link #sp}, {@link #si};
 * Davis, "Direct Methods for Sparse Linear Systems", SIAM 2006, §2.5 and §7.1). Row indices within
 * a column come in the order of A's (the transpose's sorted by construction).
 */
final class SquarePattern {
    final int n;
    final int[] ap, ai, tp, ti, tPos, sp, si;

    SquarePattern(DMatrixSparseCSC a) {
        if (a.numRows != a.numCols) throw new IllegalArgumentException("matrix is " + a.numRows + " by " + a.numCols + ", not square");
        n = a.numCols;
        ap = a.col_idx.clone();
        int nz = ap[n];
        ai = Arrays.copyOf(a.nz_rows, nz);
        tp = new int[n + 1];
        for (int q = 0; q < nz; q++) tp[ai[q] + 1]++;
        for (int i = 0; i < n; i++) tp[i + 1] += tp[i];
        ti = new int[nz];
        tPos = new int[nz];
        int[] fill = Arrays.copyOf(tp, n);
        for (int j = 0; j < n; j++) {
            for (int q = ap[j]; q < ap[j + 1]; q++) {
                int p = fill[ai[q]]++;
                ti[p] = j;
                tPos[p] = q;
            }
        }
        int[] mark = fill;
        Arrays.fill(mark, -1);
        sp = new int[n + 1];
        int[] buf = new int[2 * nz];
        int w = 0;
        for (int k = 0; k < n; k++) {
            sp[k] = w;
            for (int q = ap[k]; q < ap[k + 1]; q++) if (mark[ai[q]] != k) { mark[ai[q]] = k; buf[w++] = ai[q]; }
            for (int q = tp[k]; q < tp[k + 1]; q++) if (mark[ti[q]] != k) { mark[ti[q]] = k; buf[w++] = ti[q]; }
        }
        sp[n] = w;
        si = Arrays.copyOf(buf, w);
    }

    /** Whether the CSC matrix has this pattern's order and number of entries (its values can be used). */
    boolean fits(DMatrixSparseCSC a) {
        return a.numCols == n && a.numRows == n && a.col_idx[n] == ap[n];
    }

    /** The largest |a_kk| of A's values {@code av} on this pattern. */
    double maxDiagonal(double[] av) {
        double max = 0;
        for (int k = 0; k < n; k++) {
            for (int q = ap[k]; q < ap[k + 1]; q++) if (ai[q] == k) max = Math.max(max, Math.abs(av[q]));
        }
        return max;
    }
}
