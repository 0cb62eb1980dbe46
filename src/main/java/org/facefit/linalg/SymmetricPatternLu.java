package org.facefit.linalg;

import org.ejml.data.DMatrixSparseCSC;

/**
 * Sparse LU without pivoting, {@code A = L U} (L unit lower, U upper), for square matrices whose
 * factorization needs no pivoting, such as the row diagonally dominant M-matrices of convex
 * combination maps. The pattern of L is the one of the Cholesky factor of {@code pattern(A + Aᵀ)} and
 * U's is its transpose, so the symbolic analysis (elimination tree, row patterns by
 * {@code ereach}; Davis, "Direct Methods for Sparse Linear Systems", SIAM 2006, §4.1–4.3) is done
 * once and {@link #refactor} only recomputes values. The numeric factorization is up-looking: row k
 * of L and column k of U are two sparse triangular solves over the elimination-tree reach of k.
 *
 * <p>Apply a fill-reducing ordering first (the matrix is factored as given). Calling order:
 * {@link #precompute}, then {@link #solve} any number of times, {@link #refactor} for new values on
 * the same pattern. Not thread-safe.
 */
public final class SymmetricPatternLu {
    /** A pivot smaller than this times the largest |a_kk| means the matrix needs pivoting: refused. */
    public static final double PIVOT_TOLERANCE = 1e-12;

    private int n;
    private int[] parent;
    private int[] sp, si;          // pattern(A + Aᵀ), CSC, both triangles
    private int[] lp, li;          // strict lower L by columns = strict upper U by rows
    private double[] lx, ux, d;    // L values, U values (row j of U stored in column j), U's diagonal
    private int[] ap, ai, tp, ti;  // A and Aᵀ patterns
    private int[] tPos;            // A's value index of the entries of Aᵀ in CSC order
    private SquarePattern pattern;
    private double[] x, w;
    private int[] stack, flag, next;

    /** Symbolic analysis and numeric factorization of the n by n matrix A. */
    public void precompute(DMatrixSparseCSC a) {
        pattern = new SquarePattern(a);
        n = pattern.n;
        ap = pattern.ap;
        ai = pattern.ai;
        tp = pattern.tp;
        ti = pattern.ti;
        tPos = pattern.tPos;
        sp = pattern.sp;
        si = pattern.si;
        parent = SupernodalStructure.etree(n, sp, si);
        columnCounts();
        x = new double[n];
        w = new double[n];
        stack = new int[n];
        flag = new int[n];
        next = new int[n];
        refactor(a);
    }

    /** Column pointers of L by counting every row's reach (O(|L|)). */
    private void columnCounts() {
        int[] cnt = new int[n + 1];
        int[] mark = new int[n];
        java.util.Arrays.fill(mark, -1);
        for (int k = 0; k < n; k++) {
            mark[k] = k;
            for (int q = sp[k]; q < sp[k + 1]; q++) {
                int i = si[q];
                if (i > k) continue;
                for (; mark[i] != k; i = parent[i]) { cnt[i + 1]++; mark[i] = k; }
            }
        }
        for (int k = 0; k < n; k++) cnt[k + 1] += cnt[k];
        lp = cnt;
        long nz = lp[n];
        li = new int[(int) nz];
        lx = new double[(int) nz];
        ux = new double[(int) nz];
        d = new double[n];
    }

    /**
     * Numeric factorization of new values of A on the pattern given to {@link #precompute}.
     *
     * @throws IllegalStateException if a pivot is (near) zero: the matrix needs pivoting or is singular
     */
    public void refactor(DMatrixSparseCSC a) {
        if (!pattern.fits(a)) throw new IllegalArgumentException("pattern differs from precompute");
        double[] av = a.nz_values;
        double tiny = PIVOT_TOLERANCE * pattern.maxDiagonal(av);
        System.arraycopy(lp, 0, next, 0, n);
        java.util.Arrays.fill(flag, -1);
        for (int k = 0; k < n; k++) {
            int top = reach(k);
            // scatter column k of A (upper part into x) and row k of A (lower part into w)
            double akk = 0;
            for (int q = ap[k]; q < ap[k + 1]; q++) {
                int i = ai[q];
                if (i < k) x[i] = av[q];
                else if (i == k) akk = av[q];
            }
            for (int q = tp[k]; q < tp[k + 1]; q++) {
                int j = ti[q];
                if (j < k) w[j] = av[tPos[q]];
            }
            double dk = akk;
            for (int s = top; s < n; s++) {
                int j = stack[s];
                double uj = x[j];              // U(j,k) = solution of L y = A(:,k)
                double lj = w[j] / d[j];       // L(k,j) = solution of Uᵀ z = A(k,:)ᵀ
                x[j] = 0;
                w[j] = 0;
                int end = next[j];
                for (int p = lp[j]; p < end; p++) {
                    int i = li[p];
                    x[i] -= lx[p] * uj;
                    w[i] -= ux[p] * lj;
                }
                dk -= lj * uj;
                li[end] = k;
                lx[end] = lj;
                ux[end] = uj;
                next[j] = end + 1;
            }
            if (!(Math.abs(dk) > tiny)) throw new IllegalStateException("LU without pivoting failed: pivot " + dk + " at row " + k);
            d[k] = dk;
        }
    }

    /** The rows j &lt; k with L(k, j) ≠ 0 in topological order, in stack[top..n-1] (Davis's cs_ereach). */
    private int reach(int k) {
        int top = n;
        flag[k] = k;
        for (int q = sp[k]; q < sp[k + 1]; q++) {
            int i = si[q];
            if (i > k) continue;
            int len = 0;
            for (; flag[i] != k; i = parent[i]) {
                stack[len++] = i;
                flag[i] = k;
            }
            while (len > 0) stack[--top] = stack[--len];
        }
        return top;
    }

    /** Solves {@code A x = b} for two right-hand sides at once (in place: b becomes x). */
    public void solve(double[] b0, double[] b1) {
        for (int j = 0; j < n; j++) {
            double y0 = b0[j], y1 = b1[j];
            if (y0 == 0 && y1 == 0) continue;
            for (int p = lp[j]; p < lp[j + 1]; p++) {
                int i = li[p];
                b0[i] -= lx[p] * y0;
                b1[i] -= lx[p] * y1;
            }
        }
        for (int j = n - 1; j >= 0; j--) {
            double s0 = b0[j], s1 = b1[j];
            for (int p = lp[j]; p < lp[j + 1]; p++) {
                int i = li[p];
                s0 -= ux[p] * b0[i];
                s1 -= ux[p] * b1[i];
            }
            b0[j] = s0 / d[j];
            b1[j] = s1 / d[j];
        }
    }

    /** Solves {@code A x = b} in place for one right-hand side. */
    public void solve(double[] b) {
        for (int j = 0; j < n; j++) {
            double y = b[j];
            if (y == 0) continue;
            for (int p = lp[j]; p < lp[j + 1]; p++) b[li[p]] -= lx[p] * y;
        }
        for (int j = n - 1; j >= 0; j--) {
            double s = b[j];
            for (int p = lp[j]; p < lp[j + 1]; p++) s -= ux[p] * b[li[p]];
            b[j] = s / d[j];
        }
    }

    /** Size n. */
    public int size() { return n; }

    /** Nonzeros of L plus U (the diagonal counted once, in U). */
    public long nonZeros() { return 2L * lp[n] + n; }
}
