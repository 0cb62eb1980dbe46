package org.facefit.linalg;

/**
 * The dense kernel of {@link SupernodalLu}: partial LU without pivoting of a frontal matrix
 * {@code F = [F11 F12; F21 F22]} (m by m, row-major, F11 the k by k pivot block). Afterwards F11
 * holds L11 (unit, strictly below the diagonal) and U11, F21 holds L21, F12 holds U12 and F22 the
 * Schur complement {@code F22 − L21 U12}. Right-looking and blocked (Golub and Van Loan, "Matrix
 * Computations", §3.2.9): a panel of {@link #BLOCK} pivots is factored column by column, then the
 * whole trailing matrix gets one rank-BLOCK update — the matrix product where nearly all the work
 * of a large front is, done four rows by two pivots at a time on contiguous copies so that the JIT
 * vectorizes the loop over the columns. Asked for two threads, a large front's panel rows and
 * trailing update are split by rows between the caller and the common pool (the same arithmetic,
 * so the same result).
 */
final class DenseFront {
    private DenseFront() {
    }

    /** Pivots per block of the right-looking blocked factorization. */
    private static final int BLOCK = 32;
    /** Below this many multiply-adds a block's update stays on the calling thread. */
    private static final long SPLIT_WORK = 1 << 19;

    /** {@link #factor(double[], int, int, double, int, boolean)} on one thread. */
    static void factor(double[] f, int m, int k, double tiny, int column) {
        factor(f, m, k, tiny, column, false);
    }

    /**
     * @param tiny       pivots of at most this magnitude are refused
     * @param column     global index of the first pivot (for the message)
     * @param twoThreads split large updates with one thread of the common pool
     * @throws IllegalStateException on a tiny pivot
     */
    static void factor(double[] f, int m, int k, double tiny, int column, boolean twoThreads) {
        double[] ub = null;
        for (int b = 0; b < k; b += BLOCK) {
            int p0 = b, p1 = Math.min(p0 + BLOCK, k), nb = p1 - p0;
            int w = m - p1;
            boolean split = twoThreads && (long) w * w * nb >= SPLIT_WORK;
            pivotBlock(f, m, p0, p1, tiny, column);
            if (w == 0) continue;
            // U's block row needs only the pivot block; each row below then needs its own L entries and
            // that block row: the rows split between the threads with one join per block
            blockRow(f, m, p0, p1);
            if (ub == null || ub.length < nb * w) ub = new double[BLOCK * w];
            for (int q = 0; q < nb; q++) System.arraycopy(f, (p0 + q) * m + p1, ub, q * w, w);
            double[] u = ub;
            if (split) {
                // the halves hold equal work: rows are w long each
                int mid = p1 + w / 2;
                Jobs.both(() -> rows(f, m, p0, nb, p1, w, u, p1, mid), () -> rows(f, m, p0, nb, p1, w, u, mid, m));
            } else {
                rows(f, m, p0, nb, p1, w, u, p1, m);
            }
        }
    }

    /** Rows i0..i1-1 below the pivot block: their L entries of the panel, then their trailing update. */
    private static void rows(double[] f, int m, int p0, int nb, int p1, int w, double[] ub, int i0, int i1) {
        panelRows(f, m, p0, p1, i0, i1);
        trailing(f, m, p0, nb, p1, w, ub, i0, i1);
    }

    /** Unblocked LU of the pivot block F[p0..p1, p0..p1]. */
    private static void pivotBlock(double[] f, int m, int p0, int p1, double tiny, int column) {
        for (int p = p0; p < p1; p++) {
            int pr = p * m;
            double piv = f[pr + p];
            if (!(Math.abs(piv) > tiny)) throw new IllegalStateException("LU without pivoting failed: pivot " + piv + " at row "
                    + (column + p));
            double inv = 1 / piv;
            for (int i = p + 1; i < p1; i++) {
                int ir = i * m;
                double lip = f[ir + p] * inv;
                f[ir + p] = lip;
                if (lip != 0) for (int j = p + 1; j < p1; j++) f[ir + j] -= lip * f[pr + j];
            }
        }
    }

    /** Rows i0..i1-1 (all at or below p1) of the panel: L21's columns p0..p1-1, by rows against the factored pivot block. */
    private static void panelRows(double[] f, int m, int p0, int p1, int i0, int i1) {
        double[] inv = new double[p1 - p0];
        for (int p = p0; p < p1; p++) inv[p - p0] = 1 / f[p * m + p];
        for (int i = i0; i < i1; i++) {
            int ir = i * m;
            for (int p = p0; p < p1; p++) {
                int pr = p * m;
                double lip = f[ir + p] * inv[p - p0];
                f[ir + p] = lip;
                if (lip != 0) for (int j = p + 1; j < p1; j++) f[ir + j] -= lip * f[pr + j];
            }
        }
    }

    /** U's block row: rows p0..p1-1 right of the panel, by forward substitution with the unit L11 block. */
    private static void blockRow(double[] f, int m, int p0, int p1) {
        int w = m - p1;
        for (int p = p0; p < p1; p++) {
            int pr = p * m;
            for (int i = p + 1; i < p1; i++) {
                int ir = i * m;
                double l = f[ir + p];
                if (l == 0) continue;
                for (int j = p1; j < m; j++) f[ir + j] -= l * f[pr + j];
            }
        }
    }

    /**
     * {@code F[i0..i1, p1..] −= L[i0..i1, p0..p0+nb) · U[p0..p0+nb), p1..]}, U's block row copied into
     * ub (nb by w): four rows at a time into scratch rows, two pivots per pass (eight products per
     * six loads and four stores of a column).
     */
    private static void trailing(double[] f, int m, int p0, int nb, int p1, int w, double[] ub, int i0, int i1) {
        double[] t0 = new double[w], t1 = new double[w], t2 = new double[w], t3 = new double[w];
        int i = i0;
        for (; i + 3 < i1; i += 4) {
            int r0 = i * m, r1 = r0 + m, r2 = r1 + m, r3 = r2 + m;
            System.arraycopy(f, r0 + p1, t0, 0, w);
            System.arraycopy(f, r1 + p1, t1, 0, w);
            System.arraycopy(f, r2 + p1, t2, 0, w);
            System.arraycopy(f, r3 + p1, t3, 0, w);
            int q = 0;
            for (; q + 1 < nb; q += 2) {
                int a = p0 + q;
                double a0 = f[r0 + a], a1 = f[r0 + a + 1], b0 = f[r1 + a], b1 = f[r1 + a + 1];
                double c0 = f[r2 + a], c1 = f[r2 + a + 1], d0 = f[r3 + a], d1 = f[r3 + a + 1];
                int u0 = q * w, u1 = u0 + w;
                for (int j = 0; j < w; j++) {
                    double x0 = ub[u0 + j], x1 = ub[u1 + j];
                    t0[j] -= a0 * x0 + a1 * x1;
                    t1[j] -= b0 * x0 + b1 * x1;
                    t2[j] -= c0 * x0 + c1 * x1;
                    t3[j] -= d0 * x0 + d1 * x1;
                }
            }
            if (q < nb) {
                double a0 = f[r0 + p0 + q], b0 = f[r1 + p0 + q], c0 = f[r2 + p0 + q], d0 = f[r3 + p0 + q];
                int u0 = q * w;
                for (int j = 0; j < w; j++) {
                    double x0 = ub[u0 + j];
                    t0[j] -= a0 * x0;
                    t1[j] -= b0 * x0;
                    t2[j] -= c0 * x0;
                    t3[j] -= d0 * x0;
                }
            }
            System.arraycopy(t0, 0, f, r0 + p1, w);
            System.arraycopy(t1, 0, f, r1 + p1, w);
            System.arraycopy(t2, 0, f, r2 + p1, w);
            System.arraycopy(t3, 0, f, r3 + p1, w);
        }
        for (; i < i1; i++) {
            // the same sums as above, so that a row's result does not depend on how the rows are grouped
            int r0 = i * m;
            System.arraycopy(f, r0 + p1, t0, 0, w);
            int q = 0;
            for (; q + 1 < nb; q += 2) {
                double a0 = f[r0 + p0 + q], a1 = f[r0 + p0 + q + 1];
                int u0 = q * w, u1 = u0 + w;
                for (int j = 0; j < w; j++) t0[j] -= a0 * ub[u0 + j] + a1 * ub[u1 + j];
            }
            if (q < nb) {
                double a0 = f[r0 + p0 + q];
                int u0 = q * w;
                for (int j = 0; j < w; j++) t0[j] -= a0 * ub[u0 + j];
            }
            System.arraycopy(t0, 0, f, r0 + p1, w);
        }
    }
}
