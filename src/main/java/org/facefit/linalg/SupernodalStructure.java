package org.facefit.linalg;

import java.util.Arrays;

/**
 * The symbolic analysis of {@link SupernodalLu}: elimination tree and column counts of the
 * Cholesky factor of {@code pattern(A + Aᵀ)} (Davis, "Direct Methods for Sparse Linear Systems",
 * SIAM 2006, §4.1–4.4), its fundamental supernodes (runs of columns j, j+1 with parent(j) = j+1,
 * j the only child, and count(j) = count(j+1) + 1; Liu, Ng and Peyton 1993), relaxed by merging a
 * supernode into its parent when the explicit zeros that adds stay few (Ashcraft and Grimes 1989),
 * and every supernode's row structure, sorted, its own columns first.
 */
final class SupernodalStructure {
    /** Supernode s holds columns first[s] .. first[s+1]-1. */
    final int[] first;
    /** Rows of supernode s: rows[rowStart[s] .. rowStart[s+1]), ascending (its columns first). */
    final int[] rowStart, rows;
    /** Parent supernode, -1 for a root. */
    final int[] parent;
    final int count;

    private SupernodalStructure(int[] first, int[] rowStart, int[] rows, int[] parent) {
        this.first = first;
        this.rowStart = rowStart;
        this.rows = rows;
        this.parent = parent;
        this.count = parent.length;
    }

    int columns(int s) { return first[s + 1] - first[s]; }

    int size(int s) { return rowStart[s + 1] - rowStart[s]; }

    /**
     * @param n  order of the matrix
     * @param sp column pointers of pattern(A + Aᵀ), both triangles
     * @param si its row indices
     */
    static SupernodalStructure of(int n, int[] sp, int[] si) {
        int[] etree = etree(n, sp, si);
        int[] cnt = columnCounts(n, sp, si, etree);
        int[] children = new int[n];
        for (int j = 0; j < n; j++) if (etree[j] >= 0) children[etree[j]]++;
        // fundamental supernodes
        int[] firstTmp = new int[n + 1];
        int ns = 0;
        for (int j = 0; j < n; j++) {
            boolean join = j > 0 && etree[j - 1] == j && children[j] == 1 && cnt[j - 1] == cnt[j] + 1;
            if (!join) firstTmp[ns++] = j;
        }
        firstTmp[ns] = n;
        // relaxed amalgamation, from the top down: supernode s joins the group that starts at s + 1
        // when it is a child of it (contiguous columns) and the zeros stay few
        int[] colsOf = new int[ns], sizeOf = new int[ns];
        for (int s = 0; s < ns; s++) {
            colsOf[s] = firstTmp[s + 1] - firstTmp[s];
            sizeOf[s] = cnt[firstTmp[s]];
        }
        boolean[] joinNext = new boolean[ns];
        int gCols = 0, gSize = 0;
        long gZeros = 0, gEntries = 0;
        for (int s = ns - 1; s >= 0; s--) {
            int last = firstTmp[s + 1] - 1;
            int nc = colsOf[s], mc = sizeOf[s];
            long entries = (long) nc * mc;
            if (s < ns - 1 && etree[last] == firstTmp[s + 1]) {
                int mNew = nc + gSize;
                long zeros = gZeros + (long) nc * (mNew - mc);
                long total = gEntries + (long) nc * mNew;
                int cols = nc + gCols;
                double frac = zeros / (double) total;
                if (cols <= 4 || (cols <= 16 && frac < 0.5) || (cols <= 48 && frac < 0.1) || frac < 0.03) {
                    joinNext[s] = true;
                    gCols = cols;
                    gSize = mNew;
                    gZeros = zeros;
                    gEntries = total;
                    continue;
                }
            }
            gCols = nc;
            gSize = mc;
            gZeros = 0;
            gEntries = entries;
        }
        int nsr = 0;
        int[] first = new int[ns + 1];
        for (int s = 0; s < ns; s++) if (s == 0 || !joinNext[s - 1]) first[nsr++] = firstTmp[s];
        first[nsr] = n;
        first = Arrays.copyOf(first, nsr + 1);
        int[] superOf = new int[n];
        for (int s = 0; s < nsr; s++) for (int j = first[s]; j < first[s + 1]; j++) superOf[j] = s;
        int[] sparent = new int[nsr];
        for (int s = 0; s < nsr; s++) {
            int p = etree[first[s + 1] - 1];
            sparent[s] = p < 0 ? -1 : superOf[p];
        }
        // row structures: own columns, A's rows below, children's rows below
        int[] childHead = new int[nsr], childNext = new int[nsr];
        Arrays.fill(childHead, -1);
        for (int s = nsr - 1; s >= 0; s--) {
            if (sparent[s] >= 0) { childNext[s] = childHead[sparent[s]]; childHead[sparent[s]] = s; }
        }
        int[] mark = new int[n];
        Arrays.fill(mark, -1);
        int[] rowStart = new int[nsr + 1];
        int[] rows = new int[Math.max(16, 2 * n)];
        int[] buf = new int[n];
        int nz = 0;
        for (int s = 0; s < nsr; s++) {
            int f = first[s], l = first[s + 1];
            int len = 0;
            for (int j = f; j < l; j++) { mark[j] = s; buf[len++] = j; }
            int below = len;
            for (int j = f; j < l; j++) {
                for (int q = sp[j]; q < sp[j + 1]; q++) {
                    int i = si[q];
                    if (i >= l && mark[i] != s) { mark[i] = s; buf[len++] = i; }
                }
            }
            for (int c = childHead[s]; c >= 0; c = childNext[c]) {
                for (int q = rowStart[c] + (first[c + 1] - first[c]); q < rowStart[c + 1]; q++) {
                    int i = rows[q];
                    if (i >= l && mark[i] != s) { mark[i] = s; buf[len++] = i; }
                }
            }
            Arrays.sort(buf, below, len);
            if (nz + len > rows.length) rows = Arrays.copyOf(rows, Math.max(nz + len, rows.length + rows.length / 2));
            System.arraycopy(buf, 0, rows, nz, len);
            rowStart[s] = nz;
            nz += len;
            rowStart[s + 1] = nz;
        }
        return new SupernodalStructure(first, rowStart, Arrays.copyOf(rows, nz), sparent);
    }

    /** Elimination tree (Liu's algorithm with path compression). */
    static int[] etree(int n, int[] sp, int[] si) {
        int[] parent = new int[n];
        int[] ancestor = new int[n];
        for (int k = 0; k < n; k++) {
            parent[k] = -1;
            ancestor[k] = -1;
            for (int q = sp[k]; q < sp[k + 1]; q++) {
                int i = si[q];
                while (i != -1 && i < k) {
                    int inext = ancestor[i];
                    ancestor[i] = k;
                    if (inext == -1) { parent[i] = k; break; }
                    i = inext;
                }
            }
        }
        return parent;
    }

    /** Nonzeros of every column of L, the diagonal included, by walking every row's reach (O(|L|)). */
    static int[] columnCounts(int n, int[] sp, int[] si, int[] parent) {
        int[] cnt = new int[n];
        int[] mark = new int[n];
        Arrays.fill(mark, -1);
        for (int k = 0; k < n; k++) {
            mark[k] = k;
            cnt[k]++;
            for (int q = sp[k]; q < sp[k + 1]; q++) {
                int i = si[q];
                if (i > k) continue;
                for (; mark[i] != k; i = parent[i]) { cnt[i]++; mark[i] = k; }
            }
        }
        return cnt;
    }
}
