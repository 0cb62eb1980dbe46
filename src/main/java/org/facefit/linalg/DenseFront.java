package org.facefit.linalg;

/**
 * The dense kernel of {@link SupernodalLu}: partial LU without pivoting of a frontal matrix
 * {@code F = [F11 F12; F21 F22]} (m by m, row-major, F11 the k by k pivot block). Afterwards F11
 * holds L11 (unit, strictly below the diagonal) and U11, F21 holds L21, F12 holds U12 and F22 the
 * Schur complement {@code F22 − L21 U12}. Right-looking and blocked (Golub and Van Loan, "Matrix
 * Computations", §3.2.9): a panel of pivots is factored column by column, then the whole trailing
 * matrix gets one rank-{@link #BLOCK} update — the matrix product where nearly all the work of a
 * large front is, done two rows by four pivots at a time on contiguous copies so that the JIT can
 * vectorize it.
 */
final class DenseFront {
    private DenseFront() {
    }

    /** Pivots per block of the right-looking blocked factorization. */
    private static final int BLOCK = 32;

    /**
     * @param tiny   pivots of at most this magnitude are refused
     * @param column global index of the first pivot (for the message)
     * @throws IllegalStateException on a tiny pivot
     */
    static void factor(double[] f, int m, int k, double tiny, int column) {
        double[] ub = null, t0 = null, t1 = null;
        for (int p0 = 0; p0 < k; p0 += BLOCK) {
            int p1 = Math.min(p0 + BLOCK, k), nb = p1 - p0;
            panel(f, m, p0, p1, tiny, column);
            int w = m - p1;
            if (w == 0) continue;
            // U block row: rows p0..p1-1 right of the panel, by forward substitution with the unit L11 block
            for (int p = p0; p < p1; p++) {
                int pr = p * m;
                for (int i = p + 1; i < p1; i++) {
                    int ir = i * m;
                    double l = f[ir + p];
                    if (l != 0) for (int j = p1; j < m; j++) f[ir + j] -= l * f[pr + j];
                }
            }
            if (ub == null || ub.length < nb * w) { ub = new double[BLOCK * w]; t0 = new double[w]; t1 = new double[w]; }
            for (int q = 0; q < nb; q++) System.arraycopy(f, (p0 + q) * m + p1, ub, q * w, w);
            trailing(f, m, p0, nb, p1, w, ub, t0, t1);
        }
    }

    /** Unblocked right-looking LU of the columns p0..p1-1 (rows p0..m-1), the updates kept inside those columns. */
    private static void panel(double[] f, int m, int p0, int p1, double tiny, int column) {
        for (int p = p0; p < p1; p++) {
            int pr = p * m;
            double piv = f[pr + p];
            if (!(Math.abs(piv) > tiny)) throw new IllegalStateException("LU without pivoting failed: pivot " + piv + " at row "
                    + (column + p));
            double inv = 1 / piv;
            for (int i = p + 1; i < m; i++) {
                int ir = i * m;
                double lip = f[ir + p] * inv;
                f[ir + p] = lip;
                if (lip != 0) for (int j = p + 1; j < p1; j++) f[ir + j] -= lip * f[pr + j];
            }
        }
    }

    /**
     * {@code F[p1.., p1..] −= L[p1.., p0..p0+nb) · U[p0..p0+nb), p1..]}, U's block row copied into ub
     * (nb by w): two rows at a time into the scratch rows t0, t1, four pivots per pass.
     */
    private static void trailing(double[] f, int m, int p0, int nb, int p1, int w, double[] ub, double[] t0, double[] t1) {
        int i = p1;
        for (; i + 1 < m; i += 2) {
            int r0 = i * m, r1 = r0 + m;
            System.arraycopy(f, r0 + p1, t0, 0, w);
            System.arraycopy(f, r1 + p1, t1, 0, w);
            int q = 0;
            for (; q + 3 < nb; q += 4) {
                double a0 = f[r0 + p0 + q], a1 = f[r0 + p0 + q + 1], a2 = f[r0 + p0 + q + 2], a3 = f[r0 + p0 + q + 3];
                double b0 = f[r1 + p0 + q], b1 = f[r1 + p0 + q + 1], b2 = f[r1 + p0 + q + 2], b3 = f[r1 + p0 + q + 3];
                int u0 = q * w, u1 = u0 + w, u2 = u1 + w, u3 = u2 + w;
                for (int j = 0; j < w; j++) {
                    double x0 = ub[u0 + j], x1 = ub[u1 + j], x2 = ub[u2 + j], x3 = ub[u3 + j];
                    t0[j] -= a0 * x0 + a1 * x1 + a2 * x2 + a3 * x3;
                    t1[j] -= b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3;
                }
            }
            for (; q < nb; q++) {
                double a0 = f[r0 + p0 + q], b0 = f[r1 + p0 + q];
                int u0 = q * w;
                for (int j = 0; j < w; j++) {
                    double x0 = ub[u0 + j];
                    t0[j] -= a0 * x0;
                    t1[j] -= b0 * x0;
                }
            }
            System.arraycopy(t0, 0, f, r0 + p1, w);
            System.arraycopy(t1, 0, f, r1 + p1, w);
        }
        for (; i < m; i++) {
            int r0 = i * m;
            for (int q = 0; q < nb; q++) {
                double a0 = f[r0 + p0 + q];
                if (a0 == 0) continue;
                int u0 = q * w;
                for (int j = 0; j < w; j++) f[r0 + p1 + j] -= a0 * ub[u0 + j];
            }
        }
    }
}
